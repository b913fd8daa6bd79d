// pide/host_sim/fault_spec.hpp - the --faults option: sensor faults of a single run.
//
//     SPEC  := ITEM (';' ITEM)*
//     ITEM  := KIND ':' KEY '=' VALUE (',' KEY '=' VALUE)*
//
//     nan:sensors=LIST,t=T,steps=N          NaN on the listed samples for N samples
//     stuck:sensors=LIST,t=T[,value=V][,duration=D]
//                                           each listed sample holds V (default: its
//                                           reading at t) from t on (for D, default: to the end)
//     dropout:t=T,duration=D                NaN on the outlet for the samples in [t, t + D)
//     spike:sensors=LIST,t=T,value=V        the listed samples read V at the one sample at t
//
//     LIST  := S ('+' S)*,   S := INDEX | INDEX '-' INDEX | outlet
//
// INDEX counts the M sensors from 0 (y = 0) to M-1 (the outlet, y = 1); `sensor`
// is a synonym of `sensors`. A fault starts at the first sample instant at or
// after t (pide/sim/sample_faults.hpp). Spaces around tokens are ignored.
// Example: nan:sensors=0-9,t=5,steps=50;spike:sensors=outlet,t=8,value=1e3
//
// Errors are UsageErrors naming the item by its position and text:
//   option --faults: item 2 'spike:sensors=outlet,t=8': spike needs value
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pide/sim/sample_faults.hpp"

namespace pide::host_sim {

enum class FaultItemKind { nan, stuck, dropout, spike };

/// A sample as written: an index, or the outlet (M-1, known with the configuration).
struct SensorRange {
    std::size_t first = 0, last = 0;  ///< inclusive
    bool outlet = false;              ///< the word `outlet` (first, last unused)
};

struct FaultItem {
    std::string text;  ///< as written, trimmed (for messages)
    FaultItemKind kind = FaultItemKind::nan;
    std::vector<SensorRange> sensors;  ///< empty for dropout
    double t_s = 0.0;
    std::optional<std::size_t> steps;  ///< nan
    std::optional<double> duration_s;  ///< dropout, stuck
    std::optional<double> value;       ///< spike, stuck
};

struct FaultSpec {
    std::string text;  ///< the whole option value
    std::vector<FaultItem> items;
};

/// Throws UsageError naming the item (see above).
FaultSpec parse_fault_spec(std::string_view text);

/// The faults of spec on a configuration of sensor_count sensors at period_s, for a run
/// of t_end_s. Throws UsageError naming the item: a sensor beyond M-1, a start after
/// t_end, a duration that covers no sample instant.
std::vector<pide::sim::SampleFault> resolve_faults(const FaultSpec& spec, double period_s, std::size_t sensor_count,
                                                   double t_end_s);

}  // namespace pide::host_sim
