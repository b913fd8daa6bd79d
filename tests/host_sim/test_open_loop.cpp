// Open loop (U = 0 after the input history) against the figures of docs/numerics.md section 6.
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/initial_state.hpp"
#include "loop_support.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <span>

namespace {

using namespace pide::sim;
using pide::sim::test::norm_at;

RunResult open_loop(double d1, double d2) {
    constexpr double pi = std::numbers::pi;
    LoopSpec spec;
    spec.plant = {[](double x) { return std::sin(pi * x); }, [](double x, double y) { return std::exp(x + y * y); },
                  d1, d2};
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
