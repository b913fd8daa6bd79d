// pide/sim/loop_setup.hpp - from a configuration and run settings to a loop:
// the plant with its true delays, the plant grid, the completed initial data,
// and the firmware controller's parameters and preload.
//
//     D1_true = settings.d1_true_s or config D1,  D2_true likewise   (0 < D <= kMaxTrueDelay)
//     N       = settings.plant_grid (check_plant_grid) or default_plant_grid(T, M, D2_true)
//     t_end   <= kMaxSamples T,   D2_true N <= kMaxOutletSamples (the memory of a run)
//     preload: U(-l T) = input_history(-l T),  u(1, -l T) = outlet_history(-l T), the input's
//              past continuous (pide::PastInput::continuous: InputLine holds only from t = 0 on)
// The controller's tables are solved within the configuration's max_table_bytes
// (pide::gains::check_table_budget, the same limit gains_gen applies).
//
// Outlet feedback (feedback = outlet): the loop's law sees the outlet alone (M = 1;
// any plant grid with h <= T, D2 fits), and its filters reach back past the
// initial histories (k_y over 1 + D2 and more, k_u over 2 + D1 + D2): the preload
// gives the known past, U over [-D1, 0) and y over [-D2, 0) of the plant's true
// delays, and 0 before it (preload_known_histories). The observer's estimate is
// exact from t = 1 on whatever the older past was.
#pragma once

#include "pide/gains/config.hpp"
#include "pide/runtime_controller.hpp"
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/run_types.hpp"

#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace pide::gains {
struct Generated;
}

namespace pide::sim {

inline constexpr double kMaxTrueDelay = 1e4;      ///< [s]
inline constexpr double kMaxSamples = 2e7;        ///< trace rows of a run (32 B each)
inline constexpr double kMaxOutletSamples = 2e7;  ///< outlet delay line (8 B each)

/// Throws std::invalid_argument on delays or t_end out of range, or a plant grid the loop cannot use.
LoopSpec make_loop_spec(const pide::gains::Config& config, const RunSettings& settings);

/// The controller's parameters with tables solved now (pide::gains::generate); throws
/// pide::gains::ConfigError when they exceed config.max_table_bytes.
pide::RuntimeParameters runtime_parameters(const pide::gains::Config& config);
/// The controller's parameters of tables already generated.
pide::RuntimeParameters runtime_parameters(const pide::gains::Generated& generated);

/// The controller of a configuration and, for outlet feedback, the observer gain of the same solve.
struct ControllerDesign {
    pide::RuntimeParameters parameters;
    std::function<double(double)> injection_gain;  ///< p(x) = -P(x, 1); empty for state feedback
};
ControllerDesign controller_design(const pide::gains::Config& config);

/// The reference observer of an outlet-feedback design (the configuration's c, f and delays).
ReferenceObserverSpec reference_observer_spec(const pide::gains::Config& config, const ControllerDesign& design);

/// 1 + D1 + D2 of the configuration (the controller's delays).
double finite_time_s(const pide::gains::Config& config);

/// The run's finite time and the controller's D2 (RunResult::loop_input_quiet_s), from the configuration.
void set_design_times(RunResult& result, const pide::gains::Config& config);

/// Preloads any firmware controller with the run's initial histories.
template <class Controller>
void preload_histories(Controller& controller, const InitialState& initial, double period_s) {
    using Scalar = decltype(controller.last_applied());
    controller.preload(
        [&](std::size_t lag) {
            return static_cast<Scalar>(initial.input_history(-static_cast<double>(lag) * period_s));
        },
        [&](std::size_t lag) {
            return static_cast<Scalar>(initial.outlet_history(-static_cast<double>(lag) * period_s));
        },
        pide::PastInput::continuous);
}

/// Preloads with the known past only: lags beyond known_input_s (U) or known_outlet_s (y) get 0.
template <class Controller>
void preload_known_histories(Controller& controller, const InitialState& initial, double period_s, double known_input_s,
                             double known_outlet_s) {
    using Scalar = decltype(controller.last_applied());
    const auto known = [period_s](std::size_t lag, double window_s) {
        return static_cast<double>(lag) * period_s <= window_s * (1.0 + 1e-12);
    };
    controller.preload(
        [&](std::size_t lag) {
            return static_cast<Scalar>(
                known(lag, known_input_s) ? initial.input_history(-static_cast<double>(lag) * period_s) : 0.0);
        },
        [&](std::size_t lag) {
            return static_cast<Scalar>(
                known(lag, known_outlet_s) ? initial.outlet_history(-static_cast<double>(lag) * period_s) : 0.0);
        },
        pide::PastInput::continuous);
}

/// preload_histories for state feedback, preload_known_histories (the spec's true delays) for outlet feedback.
template <class Controller>
void preload_loop(Controller& controller, const pide::RuntimeParameters& parameters, const LoopSpec& spec) {
    if (parameters.feedback == pide::Feedback::outlet)
        preload_known_histories(controller, spec.initial, spec.period_s, spec.plant.input_delay_s,
                                spec.plant.state_delay_s);
    else
        preload_histories(controller, spec.initial, spec.period_s);
}

/// The controller's last_status() as the loop's StatusReader.
template <class Controller>
StatusReader controller_status(const Controller& controller) {
    return [&controller] { return controller.last_status(); };
}

/// Wraps a firmware controller (step(const Scalar*)) as a ControlLaw.
template <class Controller>
ControlLaw controller_law(Controller& controller) {
    using Scalar = decltype(controller.last_applied());
    auto buffer = std::make_shared<std::vector<Scalar>>();
    return [&controller, buffer](std::span<const double> samples) {
        buffer->resize(samples.size());
        for (std::size_t j = 0; j < samples.size(); ++j) (*buffer)[j] = static_cast<Scalar>(samples[j]);
        return static_cast<double>(controller.step(buffer->data()));
    };
}

}  // namespace pide::sim
