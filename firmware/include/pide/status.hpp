// pide/status.hpp - what one controller step reports, and the fault policy.
//
// A bad sample is never stored: one that is not finite, outside the header's
// sensor_range, or (hold_midpoint) whose mean across the held input's jump
// overflows. The sensor's last good value is used and the step's flags and
// counters say so. After max_bad_outlet_steps consecutive bad outlet samples
// (u(1,t) drives the state-delay history) the controller applies safe_output
// until the outlet is good again; the input history then holds safe_output,
// the value actually applied.
//
// StepStatus::flags is a std::uint32_t of the bits below. kStatusFlags lists
// each bit with its C name: gains_gen writes the C interface's
// <PREFIX>_STATUS_<c_name> macros from it (pide/gains/c_api_writer.hpp).
// Adding a flag: its constant (the next bit) and its entry in kStatusFlags.
#pragma once

#include <cstddef>
#include <cstdint>

namespace pide {

/// The bits of StepStatus::flags. kCommandOutOfRange: the law's command, before the
/// output filter and the clamp, is outside [-command_limit, command_limit] (or the
/// saturation range when the header has no command_limit); it is still applied.
inline constexpr std::uint32_t kStatusOk = 0;
inline constexpr std::uint32_t kSensorSampleBad = 1u << 0;    ///< a sensor y_j < 1 was bad
inline constexpr std::uint32_t kOutletSampleBad = 1u << 1;    ///< the outlet sample u(1, t_k) was bad
inline constexpr std::uint32_t kSafeOutput = 1u << 2;         ///< safe_output applied (bad outlet run or command)
inline constexpr std::uint32_t kSaturated = 1u << 3;          ///< the filtered command was clipped to [lo, hi]
inline constexpr std::uint32_t kCommandNotFinite = 1u << 4;   ///< the law's value was not finite (never applied)
inline constexpr std::uint32_t kCommandOutOfRange = 1u << 5;  ///< the law's command was out of range

/// One flag of StepStatus::flags as the C interface names it.
struct StatusFlagSpec {
    std::uint32_t flag;
    const char* name;     ///< the constant above, e.g. "kCommandOutOfRange"
    const char* c_name;   ///< the C macro is <PREFIX>_STATUS_<c_name>, e.g. "COMMAND_OUT_OF_RANGE"
    const char* meaning;  ///< the C macro's comment
};

/// Every flag, in bit order.
inline constexpr StatusFlagSpec kStatusFlags[] = {
    {kSensorSampleBad, "kSensorSampleBad", "SENSOR_SAMPLE_BAD",
     "a sensor y_j < 1 was bad (not finite, or outside sensor_range)"},
    {kOutletSampleBad, "kOutletSampleBad", "OUTLET_SAMPLE_BAD",
     "the outlet sample was bad (not finite, or outside sensor_range)"},
    {kSafeOutput, "kSafeOutput", "SAFE_OUTPUT", "safe_output applied"},
    {kSaturated, "kSaturated", "SATURATED", "the command was clipped to the saturation limits"},
    {kCommandNotFinite, "kCommandNotFinite", "COMMAND_NOT_FINITE",
     "the law produced a non-finite value (never applied)"},
    {kCommandOutOfRange, "kCommandOutOfRange", "COMMAND_OUT_OF_RANGE",
     "the law's command is outside [-command_limit, command_limit] (or the saturation range); still applied"},
};

inline constexpr std::size_t kStatusFlagCount = sizeof(kStatusFlags) / sizeof(kStatusFlags[0]);

namespace detail {

/// Flag i is bit i: none is missing, repeated or out of order.
constexpr bool status_flags_are_bits_in_order() {
    for (std::size_t i = 0; i < kStatusFlagCount; ++i)
        if (kStatusFlags[i].flag != (1u << i)) return false;
    return true;
}

}  // namespace detail

static_assert(detail::status_flags_are_bits_in_order(), "kStatusFlags: flag i must be 1u << i, for every flag");

struct StepStatus {
    std::uint32_t flags = kStatusOk;           ///< the flags above, of the last step
    std::uint32_t bad_samples = 0;             ///< bad samples in the last step
    std::uint32_t consecutive_bad_outlet = 0;  ///< current run of bad outlet samples, saturating
    std::uint32_t total_bad_samples = 0;       ///< since reset(), saturating
    std::uint32_t total_safe_steps = 0;        ///< steps that applied safe_output, since reset()
};

template <class Scalar>
struct FaultPolicy {
    std::uint32_t max_bad_outlet_steps = 5;  ///< consecutive bad outlet samples before safe_output (>= 1)
    Scalar safe_output = Scalar(0);          ///< input applied in the safe state
};

}  // namespace pide
