#include "pide/sim/verify.hpp"

#include "pide/runtime_controller.hpp"
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/initial_state.hpp"
#include "pide/sim/input_line.hpp"
#include "pide/sim/loop_setup.hpp"

#include <cmath>
#include <stdexcept>

namespace pide::sim {

namespace {

constexpr double kLogStop = 69.0;  // ln(1e30)

template <class Scalar>
VerifyResult power_iteration(const pide::RuntimeParameters& parameters, const VerifySettings& settings,
                             const LoopSpec& spec) {
    pide::RuntimeController<Scalar> controller(parameters);
    preload_histories(controller, spec.initial, spec.period_s);
    const double window = settings.renormalise_every_s;
    const double d1 = spec.plant.input_delay_s;
    std::vector<double> log_norms;  // at t = 0, W, 2W, ...
    double next_window = 0.0;
    VerifyResult result;
    const auto observer = [&](double t_s, const Plant& plant, const InputLine& input) {
        if (t_s + 0.5 * spec.period_s < next_window) return true;
        const double energy = plant.state_energy() + input.energy_over_window(d1);
        const double log_norm = 0.5 * std::log(energy);
        if (!std::isfinite(log_norm)) return false;
        log_norms.push_back(log_norm);
        result.simulated_s = t_s;
        next_window += window;
        return std::fabs(log_norm - log_norms.front()) < kLogStop;
    };
    simulate(spec, controller_law(controller), observer);
    for (std::size_t w = 1; w < log_norms.size(); ++w)
        result.window_growth.push_back(std::exp((log_norms[w] - log_norms[w - 1]) / window));
    const std::size_t windows = result.window_growth.size();
    if (windows == 0) throw std::runtime_error("verify: the loop state is not finite from the start");
    const std::size_t first = windows / 2;
    result.growth_per_unit_time =
        std::exp((log_norms.back() - log_norms[first]) / (window * static_cast<double>(windows - first)));
    result.accepted = result.growth_per_unit_time <= 1.0 - settings.margin;
    return result;
}

}  // namespace

VerifyResult verify(const pide::gains::Config& config, const VerifySettings& settings) {
    return verify(config, runtime_parameters(config), settings);
}

VerifyResult verify(const pide::gains::Config& config, const pide::RuntimeParameters& parameters,
                    const VerifySettings& settings) {
    if (!(settings.renormalise_every_s > 0.0) || !(settings.horizon_s >= 2.0 * settings.renormalise_every_s))
        throw std::invalid_argument("verify: needs renormalise_every > 0 and horizon >= 2 windows");
    RunSettings run;
    run.t_end_s = settings.horizon_s;
    run.plant_grid = settings.plant_grid;
    run.d1_true_s = settings.d1_true_s;
    run.d2_true_s = settings.d2_true_s;
    run.field_times = 0;
    LoopSpec spec = make_loop_spec(config, run);
    const double step_s = 1.0 / static_cast<double>(spec.plant_grid);
    spec.initial = random_initial_state(settings.seed, step_s, spec.plant.input_delay_s, spec.plant.state_delay_s);
    VerifyResult result = config.scalar_is_double ? power_iteration<double>(parameters, settings, spec)
                                                  : power_iteration<float>(parameters, settings, spec);
    result.plant_grid = spec.plant_grid;
    return result;
}

}  // namespace pide::sim
