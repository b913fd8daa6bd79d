// Processor-in-the-loop image: the controller of one generated gains header on
// the Cortex-M4F, driven by host_sim --pil over semihosting (pil_session.hpp).
//
// Built by pide_pil_image() (pide_pil.cmake) with
//   PIDE_PIL_GAINS_HEADER   the header's file name, PIDE_PIL_NAMESPACE its namespace.
//
// Channel: the host's bytes are QEMU's stdin and stdout, opened by the target
// as host files "/dev/stdin" and "/dev/stdout" (SYS_OPEN, SYS_READ, SYS_WRITE;
// QEMU -semihosting-config target=native). QEMU's own messages and the fault
// report stay on its stderr.
//
// Instruction counts: instruction_counter.hpp (exact with -icount shift=7).
#include <cstddef>
#include <cstdint>

#include "instruction_counter.hpp"
#include "pil_session.hpp"
#include PIDE_PIL_GAINS_HEADER

namespace {

using Gains = PIDE_PIL_NAMESPACE::Gains;
pide_pil::ControllerOf<Gains> g_controller;

enum : std::uint32_t { kSysOpen = 0x01, kSysWrite = 0x05, kSysRead = 0x06 };

std::uint32_t semihost(std::uint32_t operation, const void* argument) {
    register std::uint32_t r0 __asm("r0") = operation;
    register const void* r1 __asm("r1") = argument;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

/// A host file through semihosting; handle 0xffffffff when it could not be opened.
class HostFile {
public:
    HostFile(const char* name, std::uint32_t mode) {
        std::uint32_t length = 0;
        while (name[length] != '\0') ++length;
        const std::uint32_t arguments[3] = {reinterpret_cast<std::uintptr_t>(name), mode, length};
        handle_ = semihost(kSysOpen, arguments);
    }
    bool is_open() const { return handle_ != 0xffffffffu; }
    /// Exactly count bytes; false at the end of the stream.
    bool read(unsigned char* data, std::size_t count) const {
        while (count > 0) {
            const std::uint32_t arguments[3] = {handle_, reinterpret_cast<std::uintptr_t>(data),
                                                static_cast<std::uint32_t>(count)};
            const std::uint32_t not_read = semihost(kSysRead, arguments);
            if (not_read >= count) return false;
            data += count - not_read;
            count = not_read;
        }
        return true;
    }
    bool write(const unsigned char* data, std::size_t count) const {
        const std::uint32_t arguments[3] = {handle_, reinterpret_cast<std::uintptr_t>(data),
                                            static_cast<std::uint32_t>(count)};
        return semihost(kSysWrite, arguments) == 0;
    }

private:
    std::uint32_t handle_ = 0xffffffffu;
};

class Link {
public:
    bool open() const { return in_.is_open() && out_.is_open(); }
    bool read(unsigned char* data, std::size_t count) const { return in_.read(data, count); }
    bool write(const unsigned char* data, std::size_t count) const { return out_.write(data, count); }

private:
    HostFile in_{"/dev/stdin", 1};    // "rb"
    HostFile out_{"/dev/stdout", 5};  // "wb"
};

}  // namespace

int main() {
    const Link link;
    if (!link.open()) return 4;
    pide_target::InstructionCounter counter;
    return pide_pil::run_pil_session<Gains>(g_controller, link, counter);
}
