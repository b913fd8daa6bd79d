#include "pide/sim/verify.hpp"

#include "pide/runtime_controller.hpp"
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/initial_state.hpp"
#include "pide/sim/input_line.hpp"
#include "pide/sim/loop_setup.hpp"
#include "pide/sim/plant_grid.hpp"
#include "pide/gains/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace pide::sim {

namespace {

constexpr double kLogStop = 69.0;  // ln(1e30): the norm moved that far, the answer is clear
constexpr double kDefaultHorizon = 60.0;
constexpr double kLeadOfLimitMode = 27.6;  // ln(1e12)

std::size_t periods_per_window(double window_s, double period_s) {
    return static_cast<std::size_t>(std::max(1.0, std::round(window_s / period_s)));
}

struct Observation {
    double t_s;
    double log_norm;  ///< ln sqrt(E)
};

enum class Stop { horizon, decayed, grew };

template <class Scalar>
VerifyResult power_iteration(const pide::RuntimeParameters& parameters, const VerifySettings& settings,
                             const LoopSpec& spec, std::size_t window_periods) {
    pide::RuntimeController<Scalar> controller(parameters);
    preload_loop(controller, parameters, spec);
    const double d1 = spec.plant.input_delay_s;
    std::vector<Observation> seen;
    Stop stop = Stop::horizon;
    std::size_t k = 0;
    const auto observer = [&](double t_s, const Plant& plant, const InputLine& input) {
        if (k++ % window_periods != 0) return true;
        const double energy = plant.state_energy() + input.energy_over_window(d1);
        const double log_norm = 0.5 * std::log(energy);
        if (seen.empty()) {
            if (!std::isfinite(log_norm))
                throw std::runtime_error("verify: the initial loop state has no finite, non-zero norm");
            seen.push_back({t_s, log_norm});
            return true;
        }
        // A state that overflowed (inf, or NaN from inf - inf) has grown; zero or underflow has decayed.
        const bool overflowed = std::isnan(log_norm) || log_norm == HUGE_VAL;
        if (overflowed || log_norm > seen.front().log_norm + kLogStop) stop = Stop::grew;
        if (log_norm < seen.front().log_norm - kLogStop) stop = Stop::decayed;
        seen.push_back({t_s, overflowed ? 1e300 : (std::isfinite(log_norm) ? log_norm : -1e300)});
        return stop == Stop::horizon;
    };
    simulate(spec, controller_law(controller), observer);

    VerifyResult result;
    result.simulated_s = seen.back().t_s;
    for (std::size_t w = 1; w < seen.size(); ++w)
        result.window_growth.push_back(
            std::exp((seen[w].log_norm - seen[w - 1].log_norm) / (seen[w].t_s - seen[w - 1].t_s)));
    const std::size_t windows = result.window_growth.size();
    const Observation& half = seen[windows / 2];
    const Observation& last = seen.back();
    result.growth_per_unit_time =
        windows == 0 ? 0.0 : std::exp((last.log_norm - half.log_norm) / (last.t_s - half.t_s));
    const double accept_below = 1.0 - settings.margin;
    if (stop == Stop::decayed) {
        result.verdict = Verdict::accepted;
        result.reason =
            "the loop state fell by more than 1e30 (or to zero) by t = " + pide::gains::three_significant(last.t_s);
    } else if (stop == Stop::grew) {
        result.verdict = Verdict::rejected;
        result.reason = "the loop state grew by more than 1e30 by t = " + pide::gains::three_significant(last.t_s);
    } else {
        const std::size_t tail = std::max(kAgreeingWindows, windows / 4);
        const Observation& tail_start = seen[windows - std::min(windows, tail)];
        const double tail_growth = std::exp((last.log_norm - tail_start.log_norm) / (last.t_s - tail_start.t_s));
        const double disagreement = std::fabs(tail_growth / result.growth_per_unit_time - 1.0);
        const double fastest = std::max(result.growth_per_unit_time, tail_growth);
        const double lead = std::log(accept_below / fastest) * tail_start.t_s;  // ln of a limit mode's lead
        if (windows >= 2 * tail && disagreement <= settings.tolerance) {
            result.verdict = result.growth_per_unit_time <= accept_below ? Verdict::accepted : Verdict::rejected;
            result.reason = "converged: the last " + std::to_string(tail) + " windows agree with the estimate to " +
                            pide::gains::three_significant(disagreement);
        } else if (windows >= 2 * tail && lead >= kLeadOfLimitMode) {
            result.verdict = Verdict::accepted;
            result.reason = "the windows disagree by " + pide::gains::three_significant(disagreement) +
                            " but decay so fast that a mode at the limit would lead by " +
                            pide::gains::three_significant(std::exp(lead)) +
                            " by t = " + pide::gains::three_significant(tail_start.t_s);
        } else {
            result.verdict = Verdict::inconclusive;
            result.reason =
                "the last " + std::to_string(tail) + " windows (growth " + pide::gains::three_significant(tail_growth) +
                ") differ from the estimate by " + pide::gains::three_significant(disagreement) + ", more than " +
                pide::gains::three_significant(settings.tolerance) + ": the power iteration has not converged";
        }
    }
    result.accepted = result.verdict == Verdict::accepted;
    return result;
}

}  // namespace

std::string verdict_name(Verdict verdict) {
    switch (verdict) {
    case Verdict::accepted: return "accepted";
    case Verdict::rejected: return "rejected";
    case Verdict::inconclusive: return "inconclusive";
    }
    return "?";
}

double minimum_horizon_s(const pide::gains::Config& config, const VerifySettings& settings) {
    return std::max(3.0 * finite_time_s(config), static_cast<double>(kMinWindows) * settings.window_s);
}

VerifyResult verify(const pide::gains::Config& config, const VerifySettings& settings) {
    return verify(config, runtime_parameters(config), settings);
}

VerifyResult verify(const pide::gains::Config& config, const pide::RuntimeParameters& parameters,
                    const VerifySettings& settings) {
    if (!(settings.window_s > 0.0) || !std::isfinite(settings.window_s) || !(settings.tolerance > 0.0))
        throw std::invalid_argument("verify: needs a finite window > 0 and a tolerance > 0");
    const double minimum = minimum_horizon_s(config, settings);
    const double horizon = settings.horizon_s.value_or(std::max(kDefaultHorizon, minimum));
    if (!(horizon >= minimum * (1.0 - 1e-12)))
        throw std::invalid_argument("verify: horizon " + pide::gains::three_significant(horizon) +
                                    " is below the minimum " + pide::gains::three_significant(minimum) +
                                    " (3 t_F = " + pide::gains::three_significant(3.0 * finite_time_s(config)) +
                                    " and " + std::to_string(kMinWindows) + " windows of " +
                                    pide::gains::three_significant(settings.window_s) + ")");
    const std::size_t window_periods = periods_per_window(settings.window_s, config.period_s);
    const double window = static_cast<double>(window_periods) * config.period_s;
    const auto windows = static_cast<std::size_t>(std::ceil(horizon / window - 1e-9));
    RunSettings run;
    run.t_end_s = static_cast<double>(windows * window_periods) * config.period_s;
    run.plant_grid = settings.plant_grid;
    run.d1_true_s = settings.d1_true_s;
    run.d2_true_s = settings.d2_true_s;
    run.field_times = 0;
    LoopSpec spec = make_loop_spec(config, run);
    const double step_s = 1.0 / static_cast<double>(spec.plant_grid);
    spec.initial = random_initial_state(settings.seed, step_s, spec.plant.input_delay_s, spec.plant.state_delay_s);
    pide::RuntimeParameters linear = parameters;
    linear.saturation_enabled = false;
    VerifyResult result = config.scalar_is_double ? power_iteration<double>(linear, settings, spec, window_periods)
                                                  : power_iteration<float>(linear, settings, spec, window_periods);
    result.saturation_removed = parameters.saturation_enabled;
    result.window_s = window;
    result.plant_grid = spec.plant_grid;
    result.plant_period_on_grid = period_on_grid(config.period_s, spec.plant_grid);
    return result;
}

}  // namespace pide::sim
