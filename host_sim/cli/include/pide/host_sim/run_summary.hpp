// pide/host_sim/run_summary.hpp - the key numbers of one run, from its trace.
//
//   peak        = max_k ||u(t_k)||                (and the t_k where it occurs)
//   after t_F   = ||u|| at the first sample t_k > t_F + T/2 (one period after t_F), where
//                 t_F is the loop's finite time, 1 + t_F with outlet feedback
//                 (RunResult::loop_finite_time_s)
//   after transit = max ||u|| over [t_fin + 1, end], t_fin = RunResult::loop_finite_time_s
//                 (the held input's sawtooth, O(T) by nature, has left the domain by then)
//   input after = max |U| over [RunResult::loop_input_quiet_s, end]: the exact loop's input is
//                 zero there
//   end         = ||u|| at the last sample
//   max |U|     = max_k |U(t_k)|
//   the steps the controller flagged (status != 0), those that applied safe_output,
//   and the samples it refused, summed over the trace
//   a PIL run: the target's instructions per step and the CPU load (pil_load.hpp)
// Ratios are relative to the peak (0 when the peak is 0).
#pragma once

#include <optional>
#include <string>

#include "pide/host_sim/pil_load.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

struct RunSummary {
    double finite_time_s = 0.0;
    double peak_norm = 0.0;
    double peak_time_s = 0.0;
    double after_tf_time_s = 0.0;         ///< NaN when the run ends before t_F
    double after_tf_norm = 0.0;           ///< NaN when the run ends before t_F
    double max_after_transit_norm = 0.0;  ///< NaN when the run ends before t_fin + 1
    double max_input_after = 0.0;         ///< NaN when the run ends before the quiet time
    double end_time_s = 0.0;
    double end_norm = 0.0;
    double max_abs_input = 0.0;
    std::size_t plant_grid = 0;
    bool period_on_grid = true;
    std::size_t flagged_steps = 0;
    std::size_t safe_output_steps = 0;
    std::size_t bad_samples = 0;
    std::string faults;          ///< the --faults value, if any (printed as given)
    std::optional<PilLoad> pil;  ///< a processor-in-the-loop run's counts (pil_load.hpp)

    double after_tf_ratio() const;
    double after_transit_ratio() const;  ///< max_after_transit_norm / peak_norm
    double input_after_ratio() const;    ///< max_input_after / max_abs_input
    double end_ratio() const;
};

/// period_s: the controller period (spacing of the trace rows).
RunSummary summarize(const pide::sim::RunResult& result, double period_s);

/// "key = value" lines (units in the key names), for summary.txt.
std::string summary_text(const RunSummary& summary);

/// The same keys as a JSON object, for summary.json (non-finite numbers as null,
/// plant_period_on_grid as a boolean, faults null when none), with the run's caption.
std::string summary_json(const RunSummary& summary, const std::string& caption);

}  // namespace pide::host_sim
