// pide/status.hpp - what one controller step reports, and the fault policy.
//
// A non-finite sample, or one outside the header's sensor_range, is never stored: the sensor's last good value is used
// and the step's flags and counters say so. After max_bad_outlet_steps
// consecutive bad outlet samples (u(1,t) drives the state-delay history) the
// controller applies safe_output until the outlet is good again; the input
// history then holds safe_output, the value actually applied.
#pragma once

#include <cstdint>

namespace pide {

enum StatusFlag : std::uint32_t {
    kStatusOk = 0,
    kSensorSampleBad = 1u << 0,    ///< a sensor y_j < 1 was bad: not finite, or outside sensor_range
    kOutletSampleBad = 1u << 1,    ///< the outlet sample u(1, t_k) was bad (the same test)
    kSafeOutput = 1u << 2,         ///< safe_output applied (bad outlet run or non-finite command)
    kSaturated = 1u << 3,          ///< the filtered command was clipped to [lo, hi]
    kCommandNotFinite = 1u << 4,   ///< the law produced a non-finite value (never applied)
    kCommandOutOfRange = 1u << 5,  ///< the law's command (before filter and clamp) is outside
                                   ///< [-command_limit, command_limit], or the saturation range
};

struct StepStatus {
    std::uint32_t flags = kStatusOk;           ///< StatusFlag bits of the last step
    std::uint32_t bad_samples = 0;             ///< bad samples (non-finite or out of sensor_range) in the last step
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
