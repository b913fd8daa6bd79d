// The reference observer of host_sim (pide/sim/reference_observer.hpp): the explicit
// outlet observer run beside the loop on the plant's grid with the plant's scheme.
// Its error e = u - uh obeys the error dynamics, which vanish after one time unit in
// continuous time: with T = one plant step (y at every step, no interpolation) what is
// left at t = 1.1 is the discretisation alone, second order in the grid. The control
// does not enter the error, so the open loop (U = 0) checks it; the gain is the
// solver's P on the same grid.
#include "pide/solver.hpp"
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/initial_state.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <span>
#include <utility>

namespace {

pide::solver::Plant kernel_plant(double d1, double d2) {
    pide::solver::Plant plant;
    plant.c = [](double x) { return std::sin(std::numbers::pi * x); };
    plant.f = [](double x, double y) { return std::exp(x + y * y); };
    plant.input_delay_s = d1;
    plant.state_delay_s = d2;
    return plant;
}

/// The open loop at T = 1/N on plant grid N with the reference observer; its e_norm trace.
pide::sim::RunResult open_loop_with_observer(std::size_t grid, double d1, double d2, double t_end_s) {
    const pide::solver::Plant k = kernel_plant(d1, d2);
    auto gain = std::make_shared<const pide::solver::ObserverGain>(pide::solver::solve_observer_gain(k, grid));
    pide::sim::LoopSpec spec;
    spec.plant = {k.c, k.f, d1, d2};
    spec.plant_grid = grid;
    spec.period_s = 1.0 / static_cast<double>(grid);
    spec.sensor_count = 1;
    spec.initial = pide::sim::complete_initial_state({}, d1, d2);
    spec.t_end_s = t_end_s;
    spec.field_times = 2;
    spec.field_points = 2;
    spec.reference = pide::sim::ReferenceObserverSpec{spec.plant, [gain](double x) { return gain->injection(x); }};
    return pide::sim::simulate(spec, [](std::span<const double>) { return 0.0; });
}

double e_norm_at(const pide::sim::RunResult& result, double t_s) {
    for (const pide::sim::TraceRow& row : result.trace)
        if (std::abs(row.t_s - t_s) < 1e-9) return row.e_norm;
    return std::nan("");
}

}  // namespace

TEST_CASE("reference observer: the error at t = 1.1 is second order in the grid (open loop, T = one plant step)") {
    for (const auto& [d1, d2] : {std::pair{1.0, 2.0}, std::pair{2.0, 1.0}}) {
        double previous = 0.0;
        for (const std::size_t grid : {100u, 200u, 400u}) {
            const pide::sim::RunResult r = open_loop_with_observer(grid, d1, d2, 3.0);
            REQUIRE(r.has_observer_error);
            const double start = e_norm_at(r, 0.0), at_1_1 = e_norm_at(r, 1.1), at_3 = e_norm_at(r, 3.0);
            MESSAGE("D1 = " << d1 << ", D2 = " << d2 << ", N = " << grid << ": e(0) = " << start
                            << ", e(1.1) = " << at_1_1 << ", e(3) = " << at_3);
            CHECK(start == doctest::Approx(std::sqrt(0.5)).epsilon(1e-6));  // u0 = sin 2 pi x, uh(., 0) = 0
            CHECK(at_1_1 <= 1e-3 * start);
            if (previous > 0.0) {
                const double order = std::log2(previous / at_1_1);
                MESSAGE("  observed order " << order);
                CHECK(order >= 1.8);
                CHECK(order <= 2.2);
            }
            previous = at_1_1;
        }
    }
}
