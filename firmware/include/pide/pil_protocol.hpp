// pide/pil_protocol.hpp - the frames of a processor-in-the-loop run: host_sim
// (plant, host) and the controller on the target, one byte stream each way.
//
// Every frame is a tag byte and fixed little-endian fields (u32, u64; f64 =
// IEEE 754 binary64 bits). The target speaks first and the host answers; one
// frame at a time, so neither side buffers more than one frame:
//
//   target -> host                                     host -> target
//   'H' u32 version, u64 config_digest, u32 sensors,
//       u32 scalar bytes, f64 ticks per instruction   (hello, once)
//   'Q' u8 history (0 input, 1 outlet), u32 lag        'A' f64 value        (preload, any number;
//                                                                            input lag 0 = U(t_0))
//   'Q' u8 2 (the past input), u32 0                   'A' f64 0 held, 1 continuous (first)
//   'R'                                                (preload done)
//                                                      'S' u32 step, f64 sample[sensors]
//   'U' u32 step, f64 U, u32 flags, u32 bad_samples,
//       u32 instructions of step()                     (one reply per 'S')
//                                                      'E' (end: the target exits with status 0)
//
// sensors is the header's sensor_count (1 for outlet feedback: the outlet
// alone); U is the applied input in the target's scalar, widened to f64 exactly;
// instructions count the target's step() alone (0 when the target cannot count).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace pide::pil {

inline constexpr std::uint32_t kProtocolVersion = 2;

enum Tag : std::uint8_t {
    kHello = 'H',
    kPreloadRequest = 'Q',
    kPreloadAnswer = 'A',
    kReady = 'R',
    kSamples = 'S',
    kReply = 'U',
    kEnd = 'E',
};

enum History : std::uint8_t {
    kInputHistory = 0,
    kOutletHistory = 1,
    kPastInput = 2,  ///< lag 0; the answer is 0 for PastInput::held, 1 for continuous
};

/// Frame sizes in bytes, tag included.
inline constexpr std::size_t kHelloBytes = 1 + 4 + 8 + 4 + 4 + 8;
inline constexpr std::size_t kPreloadRequestBytes = 1 + 1 + 4;
inline constexpr std::size_t kPreloadAnswerBytes = 1 + 8;
inline constexpr std::size_t kReadyBytes = 1;
inline constexpr std::size_t kReplyBytes = 1 + 4 + 8 + 4 + 4 + 4;
inline constexpr std::size_t kEndBytes = 1;
constexpr std::size_t samples_bytes(std::size_t sensors) { return 1 + 4 + 8 * sensors; }

inline void put_u32(unsigned char* out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out[i] = static_cast<unsigned char>(v >> (8 * i));
}
inline void put_u64(unsigned char* out, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out[i] = static_cast<unsigned char>(v >> (8 * i));
}
inline void put_f64(unsigned char* out, double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    put_u64(out, bits);
}
inline std::uint32_t get_u32(const unsigned char* in) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in[i]) << (8 * i);
    return v;
}
inline std::uint64_t get_u64(const unsigned char* in) {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(in[i]) << (8 * i);
    return v;
}
inline double get_f64(const unsigned char* in) {
    const std::uint64_t bits = get_u64(in);
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

struct Hello {
    std::uint32_t version = kProtocolVersion;
    std::uint64_t config_digest = 0;
    std::uint32_t sensor_count = 0;
    std::uint32_t scalar_bytes = 0;
    double ticks_per_instruction = 0.0;  ///< counter ticks per executed instruction (0: no count)
};

struct Reply {
    std::uint32_t step = 0;
    double applied = 0.0;
    std::uint32_t flags = 0;
    std::uint32_t bad_samples = 0;
    std::uint32_t instructions = 0;
};

inline void encode_hello(const Hello& h, unsigned char (&out)[kHelloBytes]) {
    out[0] = kHello;
    put_u32(out + 1, h.version);
    put_u64(out + 5, h.config_digest);
    put_u32(out + 13, h.sensor_count);
    put_u32(out + 17, h.scalar_bytes);
    put_f64(out + 21, h.ticks_per_instruction);
}
inline Hello decode_hello(const unsigned char* in) {
    return {get_u32(in + 1), get_u64(in + 5), get_u32(in + 13), get_u32(in + 17), get_f64(in + 21)};
}

inline void encode_reply(const Reply& r, unsigned char (&out)[kReplyBytes]) {
    out[0] = kReply;
    put_u32(out + 1, r.step);
    put_f64(out + 5, r.applied);
    put_u32(out + 13, r.flags);
    put_u32(out + 17, r.bad_samples);
    put_u32(out + 21, r.instructions);
}
inline Reply decode_reply(const unsigned char* in) {
    return {get_u32(in + 1), get_f64(in + 5), get_u32(in + 13), get_u32(in + 17), get_u32(in + 21)};
}

}  // namespace pide::pil
