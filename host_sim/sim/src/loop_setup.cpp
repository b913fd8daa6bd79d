#include "pide/sim/loop_setup.hpp"

#include "pide/gains/generate.hpp"
#include "pide/sim/initial_state.hpp"
#include "pide/sim/plant_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pide::sim {

LoopSpec make_loop_spec(const pide::gains::Config& config, const RunSettings& settings) {
    const double d1 = settings.d1_true_s.value_or(config.input_delay_s);
    const double d2 = settings.d2_true_s.value_or(config.state_delay_s);
    if (!(d1 > 0.0) || !(d2 > 0.0) || !std::isfinite(d1) || !std::isfinite(d2))
        throw std::invalid_argument("true delays must be finite and > 0: d1_true = " + std::to_string(d1) +
                                    ", d2_true = " + std::to_string(d2));
    LoopSpec spec;
    spec.plant = {config.c, config.f, d1, d2};
    spec.period_s = config.period_s;
    spec.sensor_count = config.sensor_count;
    spec.plant_grid = settings.plant_grid.value_or(default_plant_grid(config.period_s, config.sensor_count, d2).grid);
    if (spec.plant_grid < 2 || 1.0 / static_cast<double>(spec.plant_grid) > d2)
        throw std::invalid_argument("plant grid " + std::to_string(spec.plant_grid) +
                                    " is too coarse: its step must not exceed D2_true = " + std::to_string(d2));
    spec.initial = complete_initial_state(settings.initial, d1, d2);
    spec.t_end_s = settings.t_end_s;
    spec.field_times = settings.field_times;
    spec.field_points = settings.field_points;
    return spec;
}

pide::RuntimeParameters runtime_parameters(const pide::gains::Config& config) {
    const pide::gains::Generated generated = pide::gains::generate(config);
    pide::RuntimeParameters p;
    p.j1 = generated.tables.j1;
    p.g1 = generated.tables.g1;
    p.j0 = generated.tables.j0;
    p.period_s = config.period_s;
    p.input_delay_s = config.input_delay_s;
    p.state_delay_s = config.state_delay_s;
    p.sensor_count = config.sensor_count;
    p.reconstruction_factor = config.reconstruction_factor();
    p.source_correction = config.source_correction_active();
    p.spatial_correction = generated.correction.spatial;
    p.outlet_correction = generated.correction.outlet;
    p.quadrature = config.quadrature;
    p.output_filter_tau_s = config.output_filter_tau_s;
    if (config.saturation) {
        p.saturation_enabled = true;
        p.saturation_lo = config.saturation->first;
        p.saturation_hi = config.saturation->second;
    }
    return p;
}

double finite_time_s(const pide::gains::Config& config) {
    return 1.0 + config.input_delay_s + config.state_delay_s;
}

}  // namespace pide::sim
