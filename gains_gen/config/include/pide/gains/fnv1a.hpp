// pide/gains/fnv1a.hpp - FNV-1a 64, the hash of table files and of the
// canonical configuration (pide/gains/digest.hpp).
//
//     h = 0xcbf29ce484222325;  for each byte b:  h = (h xor b) * 0x100000001b3
#pragma once

#include <cstdint>
#include <string_view>

namespace pide::gains {

constexpr std::uint64_t fnv1a64(std::string_view bytes) noexcept {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const char byte : bytes) {
        hash ^= static_cast<unsigned char>(byte);
        hash *= 0x100000001b3ULL;
    }
    return hash;
}

}  // namespace pide::gains
