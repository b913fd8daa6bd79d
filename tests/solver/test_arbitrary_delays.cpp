// Delays with no small common denominator with any grid (N D1 and N D2 never
// whole), on the paper's plant, whose kernels have kinks along the
// characteristics y + D1 s = 1, D2, 1 + D2 that then fall inside cells:
//
// - observed order >= 1.9 of the tables read between nodes (801 points of each
//   table, relative to max |table|) against a Richardson-extrapolated
//   reference (4 T_2N - T_N)/3 from two much finer grids, on every halving
//   N = 40 .. 320;
// - the automatic grid reaches the default tolerance and its estimate is
//   within a factor 2 of the error measured against a solve on a 4x finer grid;
// - a state delay shorter than one solver cell (N D2 < 1) converges too;
// - a piece between two kinks about one cell wide does not fool the estimate.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "plants.hpp"

namespace {

constexpr std::size_t kSamples = 800;

struct Tables {
    std::vector<double> j1, j0, g1;
};

Tables sample(const pide::solver::KernelSolution& solution) {
    Tables tables;
    for (std::size_t k = 0; k <= kSamples; ++k) {
        const double at = static_cast<double>(k) / static_cast<double>(kSamples);
        tables.j1.push_back(solution.j1(at));
        tables.j0.push_back(solution.j0(at));
        tables.g1.push_back(solution.g1(at));
    }
    return tables;
}

/// (4 fine - coarse)/3 pointwise: the second-order term removed.
Tables extrapolated(const Tables& fine, const Tables& coarse) {
    Tables result = fine;
    auto combine = [](std::vector<double>& out, const std::vector<double>& c) {
        for (std::size_t k = 0; k < out.size(); ++k) out[k] = (4.0 * out[k] - c[k]) / 3.0;
    };
    combine(result.j1, coarse.j1);
    combine(result.j0, coarse.j0);
    combine(result.g1, coarse.g1);
    return result;
}

double max_difference(const Tables& a, const Tables& b) {
    double largest = 0.0;
    for (std::size_t k = 0; k <= kSamples; ++k)
        largest =
            std::max({largest, std::abs(a.j1[k] - b.j1[k]), std::abs(a.j0[k] - b.j0[k]), std::abs(a.g1[k] - b.g1[k])});
    return largest;
}

void check_order(const pide::solver::Plant& plant, std::size_t finest, bool low_rank) {
    pide::solver::SolveOptions options;
    options.allow_low_rank = low_rank;
    const pide::solver::KernelSolution fine = pide::solver::solve(plant, finest, options);
    const Tables reference = extrapolated(sample(fine), sample(pide::solver::solve(plant, finest / 2, options)));
    CAPTURE(plant.input_delay_s);
    CAPTURE(plant.state_delay_s);
    std::vector<double> errors;
    for (std::size_t grid = 40; grid <= 320; grid *= 2)
        errors.push_back(max_difference(sample(pide::solver::solve(plant, grid, options)), reference) / fine.max_abs());
    for (std::size_t k = 1; k < errors.size(); ++k) {
        const double order = std::log2(errors[k - 1] / errors[k]);
        std::printf("D1 = %.7g, D2 = %.7g: N = %u, error %.3g, order %.3f\n", plant.input_delay_s, plant.state_delay_s,
                    40u << k, errors[k], order);
        CAPTURE(k);
        CAPTURE(errors[k]);
        CHECK(order >= 1.9);
    }
}

double table_error(const pide::solver::KernelSolution& a, const pide::solver::KernelSolution& reference) {
    return max_difference(sample(a), sample(reference)) / reference.max_abs();
}

void check_auto(const pide::solver::Plant& plant) {
    CAPTURE(plant.input_delay_s);
    CAPTURE(plant.state_delay_s);
    const pide::solver::AutoSolve result = pide::solver::solve_auto(plant);
    CHECK(result.reached_tolerance);
    const double error = table_error(result.solution, pide::solver::solve(plant, 4 * result.grid));
    std::printf("auto D1 = %.7g, D2 = %.7g: N = %zu, estimate %.3g, error vs 4N %.3g, observed order %.3f\n",
                plant.input_delay_s, plant.state_delay_s, result.grid, result.error_estimate, error,
                result.observed_order);
    CAPTURE(result.grid);
    CAPTURE(result.error_estimate);
    CAPTURE(error);
    CHECK(error <= 1e-5);
    CHECK(result.error_estimate <= 2.0 * error);
    CHECK(error <= 2.0 * result.error_estimate);
}

}  // namespace

TEST_CASE("solver: second order for delays off every grid (paper plant, kinks inside cells)") {
    check_order(solver_test::paper_plant(std::sqrt(0.5), 1.2345678), 2560, true);
    check_order(solver_test::paper_plant(1.37, 0.6180339), 2560, true);   // D2 < 1: K has a kink too
    check_order(solver_test::paper_plant(2.71828, 0.31415), 2560, true);  // several delay periods per unit length
    check_order(solver_test::wavy_plant(std::sqrt(0.5), 1.2345678), 640, false);  // general (dense) path
}

TEST_CASE("solver: the automatic grid is honest for delays off every grid") {
    check_auto(solver_test::paper_plant(std::sqrt(0.5), 1.2345678));
    check_auto(solver_test::paper_plant(1.37, 0.6180339));
    check_auto(solver_test::paper_plant(1.5, 0.999));     // two kinks of J(., 0) 7e-4 apart
    check_auto(solver_test::paper_plant(0.7071, 0.001));  // D2 below one cell
}

TEST_CASE("solver: a table piece about one cell wide is refined past, or its estimate widened") {
    // J(1,.) has kinks at 1 - D1 and D2 - D1, 0.00293 apart: at N = 320 the
    // piece between them has one node, on a kink, and a chord through its ends
    // misses the piece's curvature (error 1.5e-5 while N = 160 and 320 agree).
    const pide::solver::Plant plant = solver_test::paper_plant(0.15537, 0.99707);
    check_auto(plant);
    CHECK(pide::solver::solve_auto(plant).grid > 320);
    pide::solver::AutoOptions fixed;
    fixed.grid = 320;
    const pide::solver::AutoSolve result = pide::solver::solve_auto(plant, fixed);
    const double error = table_error(result.solution, pide::solver::solve(plant, 1280));
    CAPTURE(error);
    CAPTURE(result.error_estimate);
    CHECK(result.error_estimate >= error);
}

TEST_CASE("solver: a state delay shorter than one cell (N D2 < 1)") {
    // J(s,1) = Gam(s - D2/D1)/D2 then reads Gam between the last finished level
    // and the level in progress, which enters the interpolation implicitly.
    for (double input_delay_s : {1.0, std::sqrt(0.5)}) {
        const pide::solver::Plant plant = solver_test::paper_plant(input_delay_s, 1e-3);
        CAPTURE(input_delay_s);
        const pide::solver::KernelSolution reference = pide::solver::solve(plant, 3200);  // N D2 = 3.2
        const pide::solver::KernelSolution coarse = pide::solver::solve(plant, 100);
        const pide::solver::KernelSolution fine = pide::solver::solve(plant, 400);  // N D2 = 0.4
        REQUIRE(fine.all_finite());
        const double coarse_error = table_error(coarse, reference);
        const double fine_error = table_error(fine, reference);
        std::printf("D1 = %.7g, D2 = 1e-3: error %.3g at N = 100, %.3g at N = 400\n", input_delay_s, coarse_error,
                    fine_error);
        CAPTURE(coarse_error);
        CAPTURE(fine_error);
        CHECK(fine_error <= 1e-5);
        CHECK(std::log2(coarse_error / fine_error) / 2.0 >= 1.8);
    }
}
