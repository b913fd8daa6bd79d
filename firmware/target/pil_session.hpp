// The target side of a processor-in-the-loop run (pide/pil_protocol.hpp): the
// generated controller of one gains header, driven frame by frame by the host.
//
//     hello -> preload (the controller asks each lag it needs, the host answers)
//           -> ready -> per step: samples in, step() timed, U + status + instructions out
//           -> end frame: return 0
//
// Gains::feedback picks pide::Controller (M samples) or pide::OutletController
// (the outlet sample alone); the scalar is the header's. Link is any object
// with bool read(unsigned char*, std::size_t) (exactly that many bytes, false
// at the end of the stream) and bool write(const unsigned char*, std::size_t);
// Counter has double ticks_per_instruction() and std::uint32_t instructions(F)
// that runs F and returns the instructions it took. run_pil_session returns 0
// after the end frame, 2 on a lost stream or an unexpected frame (the target
// then stops: the host sees it exit). No heap, no stdio: the state lives in the
// one static controller.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "pide/controller.hpp"
#include "pide/outlet_controller.hpp"
#include "pide/pil_protocol.hpp"

namespace pide_pil {

template <class Gains>
using ControllerOf =
    std::conditional_t<Gains::feedback == pide::Feedback::outlet, pide::OutletController<Gains, typename Gains::Scalar>,
                       pide::Controller<Gains, typename Gains::Scalar>>;

inline constexpr int kSessionDone = 0;
inline constexpr int kSessionLost = 2;

template <class Gains, class Link, class Counter>
int run_pil_session(ControllerOf<Gains>& controller, Link& link, Counter& counter) {
    using Scalar = typename Gains::Scalar;
    constexpr std::size_t kSensors = Gains::sensor_count;
    namespace pil = pide::pil;

    pil::Hello hello;
    hello.config_digest = Gains::config_digest;
    hello.sensor_count = static_cast<std::uint32_t>(kSensors);
    hello.scalar_bytes = static_cast<std::uint32_t>(sizeof(Scalar));
    hello.ticks_per_instruction = counter.ticks_per_instruction();
    unsigned char hello_frame[pil::kHelloBytes];
    pil::encode_hello(hello, hello_frame);
    if (!link.write(hello_frame, sizeof hello_frame)) return kSessionLost;

    bool lost = false;
    const auto ask = [&](pil::History history, std::size_t lag) -> Scalar {
        if (lost) return Scalar(0);
        unsigned char request[pil::kPreloadRequestBytes] = {pil::kPreloadRequest, history};
        pil::put_u32(request + 2, static_cast<std::uint32_t>(lag));
        unsigned char answer[pil::kPreloadAnswerBytes];
        lost = !link.write(request, sizeof request) || !link.read(answer, sizeof answer) ||
               answer[0] != pil::kPreloadAnswer;
        return lost ? Scalar(0) : static_cast<Scalar>(pil::get_f64(answer + 1));
    };
    controller.reset();
    const pide::PastInput past =
        ask(pil::kPastInput, 0) != Scalar(0) ? pide::PastInput::continuous : pide::PastInput::held;
    controller.preload([&](std::size_t lag) { return ask(pil::kInputHistory, lag); },
                       [&](std::size_t lag) { return ask(pil::kOutletHistory, lag); }, past);
    const unsigned char ready = pil::kReady;
    if (lost || !link.write(&ready, 1)) return kSessionLost;

    static unsigned char frame[pil::samples_bytes(kSensors)];
    static Scalar samples[kSensors];
    for (std::uint32_t expected_step = 0;; ++expected_step) {
        if (!link.read(frame, 1)) return kSessionLost;
        if (frame[0] == pil::kEnd) return kSessionDone;
        if (frame[0] != pil::kSamples || !link.read(frame + 1, sizeof frame - 1)) return kSessionLost;
        pil::Reply reply;
        reply.step = pil::get_u32(frame + 1);
        if (reply.step != expected_step) return kSessionLost;
        for (std::size_t j = 0; j < kSensors; ++j) samples[j] = static_cast<Scalar>(pil::get_f64(frame + 5 + 8 * j));
        Scalar applied = Scalar(0);
        reply.instructions = counter.instructions([&] {
            if constexpr (Gains::feedback == pide::Feedback::outlet)
                applied = controller.step(samples[0]);
            else
                applied = controller.step(samples);
        });
        const pide::StepStatus status = controller.last_status();
        reply.applied = static_cast<double>(applied);
        reply.flags = status.flags;
        reply.bad_samples = status.bad_samples;
        unsigned char reply_frame[pil::kReplyBytes];
        pil::encode_reply(reply, reply_frame);
        if (!link.write(reply_frame, sizeof reply_frame)) return kSessionLost;
    }
}

}  // namespace pide_pil
