// The automatic grid on the paper's plant with delays that are not multiples
// of the default steps: the grids are chosen with N D1 and N D2 whole, the
// tolerance is reached, the estimate is within a factor 3 of the error
// measured against a solve on a 4x finer aligned grid (201 samples of each
// table, relative to the fine max_abs), and the observed order on the aligned
// grids N_0 2^k is near 2.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plants.hpp"

namespace {

double table_error(const pide::solver::KernelSolution& a, const pide::solver::KernelSolution& b) {
    constexpr std::size_t kSamples = 200;
    double largest = 0.0;
    for (std::size_t k = 0; k <= kSamples; ++k) {
        const double at = static_cast<double>(k) / static_cast<double>(kSamples);
        largest = std::max(
            {largest, std::abs(a.j1(at) - b.j1(at)), std::abs(a.g1(at) - b.g1(at)), std::abs(a.j0(at) - b.j0(at))});
    }
    return largest;
}

void check_auto(double input_delay_s, double state_delay_s, std::size_t base) {
    const pide::solver::Plant plant = solver_test::paper_plant(input_delay_s, state_delay_s);
    CAPTURE(input_delay_s);
    CAPTURE(state_delay_s);
    const pide::solver::AutoSolve result = pide::solver::solve_auto(plant);
    CHECK(result.reached_tolerance);
    CHECK(result.grid % base == 0);
    const pide::solver::KernelSolution reference = pide::solver::solve(plant, 4 * result.grid);
    const double error = table_error(result.solution, reference) / result.max_abs;
    std::printf("auto %.2f/%.2f: N = %zu, estimate %.3g, error %.3g, %.3f s\n", input_delay_s, state_delay_s,
                result.grid, result.error_estimate, error, result.seconds);
    CHECK(result.error_estimate <= 3.0 * error);
    CHECK(error <= 3.0 * result.error_estimate);

    std::vector<double> changes;
    pide::solver::KernelSolution previous = pide::solver::solve(plant, base);
    for (std::size_t grid = 2 * base; grid <= 8 * base; grid *= 2) {
        pide::solver::KernelSolution next = pide::solver::solve(plant, grid);
        changes.push_back(table_error(next, previous));
        previous = std::move(next);
    }
    for (std::size_t k = 1; k < changes.size(); ++k) {
        const double order = std::log2(changes[k - 1] / changes[k]);
        std::printf("  order %.3f\n", order);
        CAPTURE(k);
        CHECK(order >= 1.8);
    }
}

}  // namespace

TEST_CASE("solver: automatic grid aligned with D1, D2 on the paper's plant") {
    check_auto(0.73, 1.27, 100);
    check_auto(0.37, 1.61, 100);
}
