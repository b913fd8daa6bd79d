// Open loop (U = 0 after the input history) against the figures of docs/numerics.md section 6.
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/initial_state.hpp"
#include "pide/sim/input_line.hpp"
#include "loop_support.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <span>
#include <vector>

namespace {

using namespace pide::sim;
using pide::sim::test::norm_at;

RunResult open_loop(double d1, double d2) {
    constexpr double pi = std::numbers::pi;
    LoopSpec spec;
    spec.plant = {[](double x) { return std::sin(pi * x); }, [](double x, double y) { return std::exp(x + y * y); }, d1,
                  d2};
    spec.plant_grid = 400;
    spec.period_s = 0.01;
    spec.sensor_count = 101;
    spec.initial = complete_initial_state({}, d1, d2);
    spec.t_end_s = 12.0;
    return simulate(spec, [](std::span<const double>) { return 0.0; });
}

}  // namespace

TEST_CASE("sim: open loop, paper case (i): ||u|| = 0.76, 3.7, 34 at t = 4, 8, 12") {
    const RunResult result = open_loop(1.0, 2.0);
    CHECK(norm_at(result, 4.0) == doctest::Approx(0.76).epsilon(0.02));
    CHECK(norm_at(result, 8.0) == doctest::Approx(3.7).epsilon(0.02));
    CHECK(norm_at(result, 12.0) == doctest::Approx(34.0).epsilon(0.02));
    CHECK(result.field.t_s.size() == 300);
    CHECK(result.field.u.size() == 300 * 101);
    CHECK(result.field.t_s.back() == doctest::Approx(12.0));
}

TEST_CASE("sim: open loop, paper case (ii): ||u|| = 0.16, 2.5, 47 at t = 4, 8, 12") {
    const RunResult result = open_loop(2.0, 1.0);
    CHECK(norm_at(result, 4.0) == doctest::Approx(0.16).epsilon(0.03));
    CHECK(norm_at(result, 8.0) == doctest::Approx(2.5).epsilon(0.02));
    CHECK(norm_at(result, 12.0) == doctest::Approx(47.0).epsilon(0.02));
}

namespace {

/// A loop off the grid: T = 0.00903 on plant grid 450 (h = 1/450), 11 sensors, an outlet feedback
/// that makes the input matter; records the plant time of every sample.
RunResult off_grid_loop(double d1, std::vector<double>& sample_times) {
    constexpr double pi = std::numbers::pi;
    LoopSpec spec;
    spec.plant = {[](double x) { return std::sin(pi * x); }, [](double x, double y) { return std::exp(x + y * y); }, d1,
                  2.0};
    spec.plant_grid = 450;
    spec.period_s = 0.00903;
    spec.sensor_count = 11;
    spec.initial = complete_initial_state({}, d1, 2.0);
    spec.t_end_s = 2.0;
    spec.field_times = 2;
    sample_times.clear();
    return simulate(
        spec, [](std::span<const double> samples) { return -0.5 * samples.back(); },
        [&](double, const Plant& plant, const InputLine&) {
            sample_times.push_back(plant.time_s());
            return true;
        });
}

}  // namespace

TEST_CASE("sim: off the grid, a true input delay below half a plant step never needs an input not computed yet") {
    const double h = 1.0 / 450.0, period = 0.00903;
    std::vector<double> times;
    // h/2 = 0.00111: the nearest plant step to k T can lie after k T + D1.
    for (const double d1 : {0.0005, 0.001, 1e-9}) {
        CAPTURE(d1);
        RunResult result;
        REQUIRE_NOTHROW(result = off_grid_loop(d1, times));
        REQUIRE(times.size() == result.trace.size());
        for (std::size_t k = 0; k < times.size(); ++k) {
            const double t_k = static_cast<double>(k) * period;
            CHECK(times[k] <= t_k + d1 + 1e-12);  // sampled before U_k reaches the plant
            CHECK(times[k] > t_k - h - 1e-12);    // and within one plant step of k T
        }
        for (const TraceRow& row : result.trace) CHECK(std::isfinite(row.u_norm));
    }
    // From D1 = h/2 on, samples are at the nearest plant step; just below, the run barely differs.
    const RunResult nearest = off_grid_loop(0.00112, times);
    for (std::size_t k = 0; k < times.size(); ++k)
        CHECK(std::fabs(times[k] - static_cast<double>(k) * period) <= 0.5 * h + 1e-12);
    const RunResult causal = off_grid_loop(0.001, times);
    CHECK(causal.trace.back().u_norm == doctest::Approx(nearest.trace.back().u_norm).epsilon(0.02));
}
