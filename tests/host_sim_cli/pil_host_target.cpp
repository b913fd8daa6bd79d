// A PIL target that runs on the host: the session of the Cortex-M4F image
// (firmware/target/pil_session.hpp) on stdin/stdout, for testing host_sim --pil
// without an emulator. It counts no instructions (0 per step) unless
// PIL_HOST_INSTRUCTIONS=N (every step reports N). PIL_HOST_FAULT=KIND:K
// misbehaves at step K: die (exit 9 instead of replying), garble (a reply with
// a wrong tag), hang (no reply; sleeps), wrong-step (a reply naming step K+1).
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <unistd.h>

#include "pil_session.hpp"
#include PIDE_PIL_GAINS_HEADER

namespace {

using Gains = PIDE_PIL_NAMESPACE::Gains;
pide_pil::ControllerOf<Gains> g_controller;

struct Fault {
    std::string kind;
    std::uint32_t step = 0;
};

class FdLink {
public:
    explicit FdLink(Fault fault) : fault_(std::move(fault)) {}
    bool read(unsigned char* data, std::size_t count) {
        while (count > 0) {
            const ssize_t got = ::read(0, data, count);
            if (got <= 0) return false;
            data += got;
            count -= static_cast<std::size_t>(got);
        }
        return true;
    }
    bool write(const unsigned char* data, std::size_t count) {
        unsigned char copy[pide::pil::kReplyBytes];
        if (data[0] == pide::pil::kReply && count == sizeof copy && pide::pil::get_u32(data + 1) == fault_.step) {
            std::memcpy(copy, data, count);
            if (fault_.kind == "die") std::_Exit(9);
            if (fault_.kind == "hang") std::this_thread::sleep_for(std::chrono::seconds(60));
            if (fault_.kind == "garble") copy[0] = 'X';
            if (fault_.kind == "wrong-step") pide::pil::put_u32(copy + 1, fault_.step + 1);
            data = copy;
        }
        while (count > 0) {
            const ssize_t put = ::write(1, data, count);
            if (put <= 0) return false;
            data += put;
            count -= static_cast<std::size_t>(put);
        }
        return true;
    }

private:
    Fault fault_;
};

struct FixedCounter {
    std::uint32_t per_step = 0;
    double ticks_per_instruction() const { return per_step > 0 ? 1.0 : 0.0; }
    template <class F>
    std::uint32_t instructions(F&& f) const {
        f();
        return per_step;
    }
};

}  // namespace

int main() {
    Fault fault;
    if (const char* text = std::getenv("PIL_HOST_FAULT")) {
        const std::string spec = text;
        const auto colon = spec.find(':');
        fault.kind = spec.substr(0, colon);
        fault.step = colon == std::string::npos ? 0u : static_cast<std::uint32_t>(std::stoul(spec.substr(colon + 1)));
    } else {
        fault.step = 0xffffffffu;
    }
    FixedCounter counter;
    if (const char* n = std::getenv("PIL_HOST_INSTRUCTIONS"))
        counter.per_step = static_cast<std::uint32_t>(std::stoul(n));
    FdLink link(fault);
    return pide_pil::run_pil_session<Gains>(g_controller, link, counter);
}
