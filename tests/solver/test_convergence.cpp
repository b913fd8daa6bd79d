// Observed order of accuracy: the change of the tables between successive
// grid halvings (N = 40, 80, 160, 320, compared at nodes common to all grids)
// must shrink by a factor >= 2^1.9. The kernels' kinks (from incompatible
// corner data) are on nodes when N D1 and N D2 are whole; delays that are not
// multiples of the step are tested here on the smooth plant (no kinks) and in
// test_arbitrary_delays.cpp on the paper's plant (kinks inside cells).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "plants.hpp"

namespace {

void check_order(const pide::solver::Plant& plant, bool low_rank) {
    constexpr std::size_t kGrids[] = {40, 80, 160, 320};
    pide::solver::SolveOptions options;
    options.allow_low_rank = low_rank;
    std::vector<solver_test::TableSamples> samples;
    for (std::size_t grid : kGrids)
        samples.push_back(solver_test::table_samples(pide::solver::solve(plant, grid, options), 40));
    std::vector<double> changes;
    for (std::size_t k = 1; k < samples.size(); ++k)
        changes.push_back(solver_test::max_difference(samples[k], samples[k - 1]));
    for (std::size_t k = 1; k < changes.size(); ++k) {
        const double order = std::log2(changes[k - 1] / changes[k]);
        CAPTURE(plant.input_delay_s);
        CAPTURE(plant.state_delay_s);
        CAPTURE(kGrids[k + 1]);
        CAPTURE(changes[k]);
        CHECK(order >= 1.9);
    }
}

}  // namespace

TEST_CASE("solver: second order on the paper's plant (kinks on nodes: N D1 and N D2 whole)") {
    check_order(solver_test::paper_plant(1.0, 2.0), false);
    check_order(solver_test::paper_plant(2.0, 1.0), true);
    check_order(solver_test::paper_plant(2.45, 0.7), false);
    check_order(solver_test::wavy_plant(1.5, 0.6), false);
}

TEST_CASE("solver: second order with delays that are not multiples of the step (smooth plant)") {
    check_order(solver_test::smooth_plant(0.37, 1.61), false);  // D1 < 1 < D2
    check_order(solver_test::smooth_plant(1.73, 0.43), false);  // D1 > 1 > D2, K(x,1) coupled to Fb
    check_order(solver_test::smooth_plant(3.2, 0.71), false);   // several delay periods per unit length
    check_order(solver_test::smooth_plant(0.45, 2.3), false);
    check_order(solver_test::smooth_plant(1.1, 0.3), true);
}
