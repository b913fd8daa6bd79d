#include "pide/sim/loop_setup.hpp"

#include "pide/gains/generate.hpp"
#include "pide/gains/number_format.hpp"
#include "pide/gains/table_budget.hpp"
#include "pide/sim/initial_state.hpp"
#include "pide/sim/plant_grid.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace pide::sim {

LoopSpec make_loop_spec(const pide::gains::Config& config, const RunSettings& settings) {
    const double d1 = settings.d1_true_s.value_or(config.input_delay_s);
    const double d2 = settings.d2_true_s.value_or(config.state_delay_s);
    if (!(d1 > 0.0) || !(d2 > 0.0) || !(d1 <= kMaxTrueDelay) || !(d2 <= kMaxTrueDelay))
        throw std::invalid_argument(
            "true delays must be > 0 and at most " + pide::gains::shortest_decimal(kMaxTrueDelay) +
            ": d1_true = " + pide::gains::shortest_decimal(d1) + ", d2_true = " + pide::gains::shortest_decimal(d2));
    if (!(settings.t_end_s >= 0.0) || !(settings.t_end_s <= kMaxSamples * config.period_s))
        throw std::invalid_argument("t_end = " + pide::gains::shortest_decimal(settings.t_end_s) +
                                    " must be >= 0 and at most " +
                                    std::to_string(static_cast<std::size_t>(kMaxSamples)) + " periods (" +
                                    pide::gains::shortest_decimal(kMaxSamples * config.period_s) + ")");
    LoopSpec spec;
    spec.plant = {config.c, config.f, d1, d2};
    spec.period_s = config.period_s;
    spec.sensor_count = config.sensor_count;
    // The outlet alone puts no sensor inside the plant: every grid has it on a node.
    const std::size_t grid_sensors = config.feedback == pide::Feedback::outlet ? 2 : config.sensor_count;
    if (settings.plant_grid) check_plant_grid(config.period_s, grid_sensors, d2, *settings.plant_grid);
    spec.plant_grid = settings.plant_grid.value_or(default_plant_grid(config.period_s, grid_sensors, d2).grid);
    if (!(d2 * static_cast<double>(spec.plant_grid) <= kMaxOutletSamples))
        throw std::invalid_argument("d2_true = " + pide::gains::shortest_decimal(d2) + " at plant grid " +
                                    std::to_string(spec.plant_grid) + " needs more than " +
                                    std::to_string(static_cast<std::size_t>(kMaxOutletSamples)) + " outlet samples");
    spec.initial = complete_initial_state(settings.initial, d1, d2);
    spec.t_end_s = settings.t_end_s;
    spec.field_times = settings.field_times;
    spec.field_points = settings.field_points;
    spec.faults = settings.faults;
    spec.noise = settings.noise;
    return spec;
}

pide::RuntimeParameters runtime_parameters(const pide::gains::Config& config) {
    return controller_design(config).parameters;
}

pide::RuntimeParameters runtime_parameters(const pide::gains::Generated& generated) {
    pide::RuntimeParameters p;
    static_cast<pide::GainsSettings&>(p) = pide::gains::gains_settings(generated);
    p.j1 = generated.tables.j1;
    p.g1 = generated.tables.g1;
    p.j0 = generated.tables.j0;
    p.spatial_correction = generated.correction.spatial;
    p.outlet_correction = generated.correction.outlet;
    p.jump_correction = generated.correction.jump;
    p.k_y = generated.filter.k_y;
    p.k_u = generated.filter.k_u;
    p.outlet_history_sums = generated.history.outlet;
    p.input_history_sums = generated.history.input;
    return p;
}

ControllerDesign controller_design(const pide::gains::Config& config) {
    pide::gains::check_table_budget(config);
    const pide::gains::Generated generated = pide::gains::generate(config);
    ControllerDesign design;
    design.parameters = runtime_parameters(generated);
    if (generated.outlet) {
        auto gain = std::make_shared<const pide::solver::ObserverGain>(generated.outlet->gain);
        design.injection_gain = [gain](double x) { return gain->injection(x); };
    }
    return design;
}

ReferenceObserverSpec reference_observer_spec(const pide::gains::Config& config, const ControllerDesign& design) {
    if (!design.injection_gain)
        throw std::invalid_argument(config.source_path + ": the reference observer needs outlet feedback");
    return {{config.c, config.f, config.input_delay_s, config.state_delay_s}, design.injection_gain};
}

void set_design_times(RunResult& result, const pide::gains::Config& config) {
    result.finite_time_s = finite_time_s(config);
    result.state_delay_s = config.state_delay_s;
}

double finite_time_s(const pide::gains::Config& config) { return 1.0 + config.input_delay_s + config.state_delay_s; }

}  // namespace pide::sim
