// The state-feedback law at the middle of the hold (hold_midpoint.hpp, jump_history.hpp) in
// the closed loop: each of its parts matters, and the residual falls faster than the plain
// law's first order when T and the sensor spacing are halved together.
//
// m1 = max ||u|| over [t_F + 1, t_end] / peak (host_sim's max_after_transit_over_peak).
// A part is reverted by rebuilding the correction tables without it (the shift of the kernel
// by T/2, the source increment over the half period) or, for the means at the held input's
// jumps, by handing the controller samples that carry the half jump it subtracts.
#include "loop_support.hpp"
#include "pide/gains/generate.hpp"
#include "pide/gains/hold_midpoint.hpp"
#include "pide/runtime_controller.hpp"
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/loop_setup.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

using namespace pide::sim;
using namespace pide::sim::test;

namespace {

struct Variant {
    pide::gains::HoldMidpointParts parts{};
    bool means = true;     ///< the controller reads the samples as the means at the jumps
    bool midpoint = true;  ///< hold_midpoint on; off: the plain law
};

pide::gains::Config plant_config(const std::string& name, double period_s, std::size_t sensors, bool midpoint) {
    pide::gains::Config config = test_config(name);
    config.period_s = period_s;
    config.sensor_count = sensors;
    config.scalar_is_double = true;
    config.hold_midpoint = midpoint ? pide::gains::HoldMidpoint::on : pide::gains::HoldMidpoint::off;
    // Direct history sums: the variants below change the tables an exponential form would be fitted to.
    config.history_sums = pide::gains::HistorySumsSetting::direct;
    return config;
}

pide::RuntimeParameters parameters_of(const pide::gains::Config& config, const Variant& v) {
    const pide::gains::Generated generated = pide::gains::generate(config);
    pide::RuntimeParameters p = runtime_parameters(generated);
    const pide::gains::HoldMidpointParts all{};
    if (v.midpoint && (v.parts.shift != all.shift || v.parts.source != all.source)) {
        const pide::LawShape shape = pide::gains::law_shape(generated);
        const pide::solver::KernelSolution& solution = generated.solve.solution;
        const auto j1_at = [&](double y) { return solution.j1(y); };
        const auto g1_at = [&](double y) { return solution.g1(y); };
        const std::vector<double> kernel =
            pide::gains::hold_midpoint_node_kernel(shape, j1_at, g1_at, config.f, v.parts);
        pide::gains::SourceCorrectionTables tables =
            pide::gains::build_source_correction(shape, kernel.data(), config.c, config.f);
        pide::gains::add_hold_midpoint(shape, p.j1, p.g1, kernel, j1_at, g1_at, tables, v.parts);
        p.spatial_correction = tables.spatial;
        p.outlet_correction = tables.outlet;
        p.jump_correction = tables.jump;
    }
    return p;
}

double m1(const pide::gains::Config& config, const Variant& v, std::optional<std::size_t> plant_grid = {}) {
    const pide::RuntimeParameters p = parameters_of(config, v);
    RunSettings settings;
    settings.plant_grid = plant_grid;
    settings.t_end_s = 30.0;
    settings.field_times = 2;
    const LoopSpec spec = make_loop_spec(config, settings);
    pide::RuntimeController<double> controller(p);
    preload_loop(controller, p, spec);
    const ControlLaw law = controller_law(controller);
    const pide::LawShape& shape = controller.law_shape();
    std::vector<double> applied;
    const auto input = [&](long k) {
        return k >= 0 ? applied[static_cast<std::size_t>(k)]
                      : spec.initial.input_history(static_cast<double>(k) * config.period_s);
    };
    const ControlLaw stepped = [&](std::span<const double> samples) {
        std::vector<double> seen(samples.begin(), samples.end());
        if (!v.means && shape.jump_slots > 0) {
            const long k = static_cast<long>(applied.size());
            for (std::size_t j = 0; j < seen.size(); ++j) {
                const long at = k - static_cast<long>(shape.inlet_lag + j * shape.jump_stride);
                seen[j] += 0.5 * (input(at) - input(at - 1));  // the half jump the controller subtracts
            }
        }
        applied.push_back(law(seen));
        return applied.back();
    };
    const RunResult result = simulate(spec, stepped, {}, controller_status(controller));
    const double t_f = finite_time_s(config);
    const double value = max_norm_from(result, t_f + 1.0) / result.peak_norm;
    MESSAGE(config.source_path << " T = " << config.period_s << ", M = " << config.sensor_count << ", shift "
                               << v.parts.shift << ", source " << v.parts.source << ", means " << v.means
                               << ", midpoint " << v.midpoint << ", plant grid " << result.plant_grid
                               << ": m1 = " << value);
    return value;
}

}  // namespace

TEST_CASE("hold_midpoint: reverting any one part of the midpoint law raises m1 at least fivefold") {
    const pide::gains::Config config = plant_config("plant_p4_t010.conf", 0.01, 101, true);
    const double full = m1(config, {});
    CHECK(full <= 1.5e-3);  // 8.8e-4 measured; the plain law 0.158
    Variant no_shift;
    no_shift.parts.shift = false;
    Variant no_source;
    no_source.parts.source = false;
    Variant no_means;
    no_means.means = false;
    for (const Variant& v : {no_shift, no_source, no_means}) CHECK(m1(config, v) >= 5.0 * full);
    Variant plain;
    plain.midpoint = false;
    CHECK(m1(plant_config("plant_p4_t010.conf", 0.01, 101, false), plain) >= 50.0 * full);
}

TEST_CASE("hold_midpoint: m1 falls at least threefold when T and the sensor spacing are halved") {
    // Paper case (i) at T = dy = 0.02 and 0.01; the plain law halves (first order).
    const double coarse = m1(plant_config("case_i_t010.conf", 0.02, 51, true), {});
    const double fine = m1(plant_config("case_i_t010.conf", 0.01, 101, true), {});
    CHECK(coarse >= 3.5 * fine);  // 2.3e-4 / 5.7e-5 measured
    CHECK(fine <= 1e-4);
}

TEST_CASE("hold_midpoint: on P4 m1 is second order in T, and the plant grid moves it by second-order amounts") {
    // M = 101: one sensor per period at T = 0.01, two fine nodes per gap at T = 0.005 (R = 2).
    // The plant's own error must fall with its grid (h^2) for m1 to be the law's: a held jump
    // left a rounding off its node once made the plant read its delayed outlet across it as a
    // ramp, and m1 rose with the grid (9.7e-4, 1.0e-3, 1.1e-3 at 400, 800, 1600).
    const pide::gains::Config coarse = plant_config("plant_p4_t010.conf", 0.01, 101, true);
    const double at_400 = m1(coarse, {}, 400), at_800 = m1(coarse, {}, 800), at_1600 = m1(coarse, {}, 1600);
    CHECK(std::fabs(at_800 - at_400) >= 3.0 * std::fabs(at_1600 - at_800));
    CHECK(std::fabs(at_1600 - at_400) <= 0.05 * at_1600);
    const double fine = m1(plant_config("plant_p4_t010.conf", 0.005, 101, true), {}, 1600);
    CHECK(at_1600 >= 3.5 * fine);  // 8.98e-4 / 2.32e-4 measured
}
