// sample_tables: sizes and node positions of pide/layout.hpp, recomputed here
// from the formulas in that header's comment.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pide/layout.hpp"
#include "plants.hpp"

namespace {

struct Setting {
    double input_delay_s, state_delay_s, period_s;
    std::size_t sensors, factor;
    std::size_t whole_input_lags, whole_outlet_lags;  // floor(D/T), by hand
    bool input_end_node, outlet_end_node;             // D/T not whole
};

}  // namespace

TEST_CASE("solver: sample_tables puts J(1,y), G(1,1-lag/D2) and J(lag/D1,0) where pide::layout says") {
    const Setting settings[] = {
        // Paper case (i), T = 0.01, 11 sensors, reconstruction R = 10: lags whole.
        {1.0, 2.0, 0.01, 11, 10, 100, 200, false, false},
        // Non-multiples: D1/T = 456.67, D2/T = 203.33; point sensors.
        {1.37, 0.61, 0.003, 21, 1, 456, 203, true, true},
        // D1 > 1 and D2 < T-multiple mismatch on one side only.
        {2.6, 0.29, 0.02, 6, 4, 130, 14, false, true},
    };
    for (const Setting& setting : settings) {
        CAPTURE(setting.input_delay_s);
        CAPTURE(setting.state_delay_s);
        CAPTURE(setting.period_s);
        const auto solution =
            pide::solver::solve(solver_test::wavy_plant(setting.input_delay_s, setting.state_delay_s), 80);
        const pide::solver::ControllerTables tables =
            pide::solver::sample_tables(solution, setting.period_s, setting.sensors, setting.factor);

        const std::size_t spatial = (setting.sensors - 1) * setting.factor + 1;
        REQUIRE(tables.j1.size() == spatial);
        REQUIRE(tables.j1.size() == pide::layout::spatial_node_count(setting.sensors, setting.factor));
        for (std::size_t i = 0; i < spatial; ++i)
            CHECK(tables.j1[i] == solution.j1(static_cast<double>(i) / static_cast<double>(spatial - 1)));

        const std::size_t outlet_nodes = setting.whole_outlet_lags + 1 + (setting.outlet_end_node ? 1 : 0);
        REQUIRE(tables.g1.size() == outlet_nodes);
        REQUIRE(tables.g1.size() == pide::layout::delay_grid(setting.state_delay_s, setting.period_s).node_count);
        for (std::size_t m = 0; m <= setting.whole_outlet_lags; ++m) {
            const double y = 1.0 - static_cast<double>(m) * setting.period_s / setting.state_delay_s;
            CHECK(std::abs(tables.g1[m] - solution.g1(std::max(0.0, y))) <= 1e-12 * solution.max_abs());
        }
        CHECK(tables.g1.front() == solution.g1(1.0));
        CHECK(std::abs(tables.g1.back() - solution.g1(0.0)) <= 1e-12 * solution.max_abs());  // lag = D2

        const std::size_t input_nodes = setting.whole_input_lags + 1 + (setting.input_end_node ? 1 : 0);
        REQUIRE(tables.j0.size() == input_nodes);
        REQUIRE(tables.j0.size() == pide::layout::delay_grid(setting.input_delay_s, setting.period_s).node_count);
        for (std::size_t m = 0; m <= setting.whole_input_lags; ++m) {
            const double s = static_cast<double>(m) * setting.period_s / setting.input_delay_s;
            CHECK(std::abs(tables.j0[m] - solution.j0(std::min(1.0, s))) <= 1e-12 * solution.max_abs());
        }
        CHECK(tables.j0.front() == solution.j0(0.0));
        CHECK(std::abs(tables.j0.back() - solution.j0(1.0)) <= 1e-12 * solution.max_abs());  // lag = D1
        // The two tables share J(1,0) and J(0,0) = K(0,0).
        CHECK(tables.j1.front() == doctest::Approx(tables.j0.back()).epsilon(1e-12));
    }
}

TEST_CASE("solver: sample_tables rejects a non-positive period, too few sensors, a zero factor") {
    const auto solution = pide::solver::solve(solver_test::paper_plant(1.0, 2.0), 20);
    CHECK_THROWS_AS(pide::solver::sample_tables(solution, 0.0, 11, 1), std::invalid_argument);
    CHECK_THROWS_AS(pide::solver::sample_tables(solution, 0.01, 1, 1), std::invalid_argument);
    CHECK_THROWS_AS(pide::solver::sample_tables(solution, 0.01, 11, 0), std::invalid_argument);
}

TEST_CASE("solver: tables sampled off the solver's nodes keep the accuracy the Richardson estimate reports") {
    // Paper case (ii): J(s,0) has a kink at s = 1/D1 = 0.5 (the corner characteristic),
    // and the input-delay lags (T = 0.001) sample it densely on both sides.
    const auto plant = solver_test::paper_plant(2.0, 1.0);
    const pide::solver::AutoSolve automatic = pide::solver::solve_auto(plant);
    const pide::solver::KernelSolution fine = pide::solver::solve(plant, 1280);
    const auto tables = pide::solver::sample_tables(automatic.solution, 0.001, 101, 10);
    const auto reference = pide::solver::sample_tables(fine, 0.001, 101, 10);
    double worst = 0.0;
    for (std::size_t i = 0; i < tables.j1.size(); ++i)
        worst = std::max(worst, std::abs(tables.j1[i] - reference.j1[i]));
    for (std::size_t i = 0; i < tables.g1.size(); ++i)
        worst = std::max(worst, std::abs(tables.g1[i] - reference.g1[i]));
    for (std::size_t i = 0; i < tables.j0.size(); ++i)
        worst = std::max(worst, std::abs(tables.j0[i] - reference.j0[i]));
    const double estimate = automatic.error_estimate * automatic.max_abs;
    CAPTURE(worst);
    CAPTURE(estimate);
    CHECK(worst <= 2.0 * estimate);
}
