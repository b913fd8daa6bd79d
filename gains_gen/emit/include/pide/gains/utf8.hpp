// pide/gains/utf8.hpp - reading UTF-8 for messages and JSON: where a
// well-formed character starts and ends, and its code point.
//
//     lead byte   continuation bytes   code points
//     0xxxxxxx    -                    U+0000  .. U+007F
//     110xxxxx    10xxxxxx             U+0080  .. U+07FF
//     1110xxxx    10xxxxxx x2          U+0800  .. U+FFFF (not U+D800 .. U+DFFF)
//     11110xxx    10xxxxxx x3          U+10000 .. U+10FFFF
//
// Overlong forms, surrogates, values above U+10FFFF, stray continuation
// bytes and sequences cut short are not well-formed.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace pide::gains::utf8 {

/// Length (1 .. 4) of the well-formed character at text[at], its code point in
/// *code; 0 when the byte there does not start one.
constexpr std::size_t sequence_length(std::string_view text, std::size_t at, char32_t* code = nullptr) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned lead = byte(at);
    const std::size_t length = lead < 0x80           ? 1
                               : (lead >> 5) == 0x6  ? 2
                               : (lead >> 4) == 0xE  ? 3
                               : (lead >> 3) == 0x1E ? 4
                                                     : 0;
    if (length == 0 || at + length > text.size()) return 0;
    char32_t value = length == 1 ? lead : lead & (0x7Fu >> length);
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(at + k) & 0xC0) != 0x80) return 0;
        value = (value << 6) | (byte(at + k) & 0x3Fu);
    }
    constexpr char32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (value < smallest[length] || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return 0;
    if (code != nullptr) *code = value;
    return length;
}

/// "U+2212": the code point in at least four upper-case hex digits.
inline std::string code_point_name(char32_t code) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "U+%04lX", static_cast<unsigned long>(code));
    return buffer;
}

}  // namespace pide::gains::utf8
