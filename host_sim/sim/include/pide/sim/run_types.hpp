// pide/sim/run_types.hpp - what a closed-loop run takes and returns.
//
// A run samples the plant every controller period T (zero-order hold on the
// input); trace rows are those sample instants, the field is u(x,t) on a coarse
// uniform (time x space) grid for plotting, row-major: u[r * x.size() + q].
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "pide/sim/outlet_noise.hpp"
#include "pide/sim/sample_faults.hpp"

namespace pide::sim {

enum class Scenario { open, nominal, compensated };

struct ScenarioNames {
    Scenario scenario;
    const char* word;         ///< on the command line (--scenario) and in captions
    const char* description;  ///< in progress lines and pages
};

inline constexpr ScenarioNames kScenarios[] = {
    {Scenario::open, "open", "open loop"},
    {Scenario::nominal, "nominal", "nominal (delay-free) law"},
    {Scenario::compensated, "compensated", "delay-compensated law"},
};

constexpr const ScenarioNames& scenario_names(Scenario s) {
    for (const ScenarioNames& names : kScenarios)
        if (names.scenario == s) return names;
    return kScenarios[0];
}

/// Empty functions take the paper's defaults (see initial_state.hpp).
struct InitialState {
    std::function<double(double)> u0;              ///< u(x, 0), x in [0, 1]
    std::function<double(double)> input_history;   ///< U(tau), tau in [-D1, 0)
    std::function<double(double)> outlet_history;  ///< u(1, tau), tau in [-D2, 0)
};

struct RunSettings {
    std::vector<SampleFault> faults;  ///< injected into the controller's samples (sample_faults.hpp)
    OutletNoise noise;                ///< added to the outlet sample before the faults (outlet_noise.hpp)
    double t_end_s = 12.0;
    std::optional<double> d1_true_s;        ///< plant input delay; default: the controller's D1
    std::optional<double> d2_true_s;        ///< plant state delay; default: the controller's D2
    std::optional<std::size_t> plant_grid;  ///< plant nodes - 1; default: default_plant_grid()
    std::uint64_t seed = 1;                 ///< for random initial data (verify, sweep)
    std::size_t field_times = 300, field_points = 101;
    InitialState initial;
};

struct TraceRow {
    double t_s;                     ///< sample instant k T
    double u_norm;                  ///< L2 norm of u(., t) over [0, 1]
    double input;                   ///< U applied on [t, t + T)
    double outlet;                  ///< u(1, t) of the plant (not what a fault made the controller see)
    std::uint32_t status = 0;       ///< the controller's pide::StepStatus flags of this step (0 without one)
    std::uint32_t bad_samples = 0;  ///< samples the controller refused in this step
    /// ||u - uh|| of the reference observer (reference_observer.hpp); NaN without one.
    double e_norm = std::numeric_limits<double>::quiet_NaN();
};

struct Field {
    std::vector<double> t_s, x;
    std::vector<double> u;  ///< t_s.size() x x.size(), row-major
};

/// What a processor-in-the-loop run (run_pil, pil_target.hpp) adds: the target's count per step.
struct PilRecord {
    std::vector<std::uint32_t> step_instructions;  ///< instructions of step() per trace row
    double ticks_per_instruction = 0.0;            ///< the target's counter resolution (> 2: exact counts)
    std::size_t scalar_bytes = 0;                  ///< 4 float, 8 double
    double cpu_hz = 0.0;                           ///< the clock the deadline is checked against
};

struct RunResult {
    std::vector<TraceRow> trace;
    Field field;
    double finite_time_s = 0.0;  ///< t_F = 1 + D1 + D2 of the controller's delays
    double state_delay_s = 0.0;  ///< D2 of the controller
    double peak_norm = 0.0;      ///< max over the trace of u_norm
    std::size_t plant_grid = 0;
    bool period_on_grid = true;       ///< false: samples at the plant step nearest to k T (no grid fits)
    bool has_observer_error = false;  ///< the trace's e_norm is set (outlet feedback)
    std::optional<PilRecord> pil;     ///< set by run_pil only

    /// When the compensated loop reaches zero: t_F, or 1 + t_F with outlet feedback
    /// (the observer's error vanishes one time unit after the start).
    double loop_finite_time_s() const { return finite_time_s + (has_observer_error ? 1.0 : 0.0); }
    /// From when the exact loop's input is zero: 1 + D2 (anything applied later reaches the
    /// domain after t_F), 2 + D2 with outlet feedback.
    double loop_input_quiet_s() const { return 1.0 + state_delay_s + (has_observer_error ? 1.0 : 0.0); }
};

}  // namespace pide::sim
