// The cross approximation of f (pide::solver::cross_approximation): the rank
// it chooses for kernels of known numerical rank above the old cap of 8, its
// error against f evaluated independently on every node, and the solver's use
// of it (tables against the general path, the error in the estimate). Also the
// tables-only solve against the full one.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "low_rank_error.hpp"
#include "plants.hpp"

namespace {

using Kernel = std::function<double(double, double)>;

/// Rank of complete cross approximation (full pivoting on all (grid+1)^2
/// samples) to max |residual| <= tolerance max |f|: the reference rank.
std::size_t full_pivot_rank(const Kernel& f, std::size_t grid, double tolerance) {
    const std::size_t nodes = grid + 1;
    std::vector<double> residual(nodes * nodes);
    double largest = 0.0;
    for (std::size_t j = 0; j < nodes; ++j)
        for (std::size_t i = 0; i < nodes; ++i) {
            residual[j * nodes + i] = f(static_cast<double>(i) / static_cast<double>(grid),
                                        static_cast<double>(j) / static_cast<double>(grid));
            largest = std::max(largest, std::abs(residual[j * nodes + i]));
        }
    for (std::size_t rank = 0;; ++rank) {
        const auto pivot = std::max_element(residual.begin(), residual.end(),
                                            [](double a, double b) { return std::abs(a) < std::abs(b); });
        if (std::abs(*pivot) <= tolerance * largest) return rank;
        const std::size_t at = static_cast<std::size_t>(pivot - residual.begin());
        const std::size_t pi = at % nodes, pj = at / nodes;
        const double value = *pivot;
        const std::vector<double> row(residual.begin() + static_cast<std::ptrdiff_t>(pj * nodes),
                                      residual.begin() + static_cast<std::ptrdiff_t>((pj + 1) * nodes));
        std::vector<double> column(nodes);
        for (std::size_t j = 0; j < nodes; ++j) column[j] = residual[j * nodes + pi];
        for (std::size_t j = 0; j < nodes; ++j)
            for (std::size_t i = 0; i < nodes; ++i) residual[j * nodes + i] -= column[j] * row[i] / value;
    }
}

double table_difference(const pide::solver::KernelSolution& a, const pide::solver::KernelSolution& b) {
    double difference = 0.0;
    for (std::size_t k = 0; k <= 400; ++k) {
        const double at = static_cast<double>(k) / 400.0;
        difference = std::max(
            {difference, std::abs(a.j1(at) - b.j1(at)), std::abs(a.j0(at) - b.j0(at)), std::abs(a.g1(at) - b.g1(at))});
    }
    return difference / a.max_abs();
}

pide::solver::Plant plant_with(const Kernel& f) {
    pide::solver::Plant plant = solver_test::paper_plant(2.0, 1.0);
    plant.f = f;
    return plant;
}

}  // namespace

TEST_CASE("solver: cross approximation finds the numerical rank above 8 of smooth kernels") {
    // The reference rank: complete cross approximation on every sample of a
    // 200-cell grid (8 for exp(xy), 13 for exp(-4 (y-x)^2) at 1e-12 in the max
    // norm). The partial one samples rows, columns and a lattice only and
    // needs at most a few more terms.
    const Kernel kernels[] = {
        [](double x, double y) { return std::exp(x * y); },
        [](double x, double y) { return std::exp(-4.0 * (y - x) * (y - x)); },
    };
    const std::size_t reference[] = {full_pivot_rank(kernels[0], 200, 1e-12), full_pivot_rank(kernels[1], 200, 1e-12)};
    CHECK(reference[0] >= 8);
    CHECK(reference[1] >= 12);
    for (const std::size_t grid : {200, 1000}) {
        for (std::size_t k = 0; k < 2; ++k) {
            const Kernel& f = kernels[k];
            CAPTURE(grid);
            CAPTURE(reference[k]);
            const auto factors = pide::solver::cross_approximation(f, grid, 1e-12);
            REQUIRE(factors.has_value());
            CAPTURE(factors->rank);
            CHECK(factors->rank + 1 >= reference[k]);
            CHECK(factors->rank <= reference[k] + 2);
            const double error = solver_test::low_rank_error(f, *factors, grid).relative();
            CAPTURE(error);
            CAPTURE(factors->relative_error);
            CHECK(factors->relative_error <= 1e-12);
            CHECK(error <= 2e-12);
            // The lattice's estimate is within a factor of a few of the error on the whole grid.
            CHECK(factors->relative_error >= 0.1 * error);
        }
    }
}

TEST_CASE("solver: cross approximation of a separable kernel is exact in rank, refuses a non-finite or too high rank") {
    const Kernel rank_one = [](double x, double y) { return std::exp(x + y * y); };
    const auto one = pide::solver::cross_approximation(rank_one, 500, 1e-12);
    REQUIRE(one.has_value());
    CHECK(one->rank == 1);
    CHECK(solver_test::low_rank_error(rank_one, *one, 500).relative() <= 1e-15);
    const auto zero = pide::solver::cross_approximation([](double, double) { return 0.0; }, 64, 1e-12);
    REQUIRE(zero.has_value());
    CHECK(zero->rank == 0);
    CHECK_FALSE(pide::solver::cross_approximation([](double x, double y) { return 1.0 / (x - y); }, 64, 1e-12));
    const Kernel peaked = [](double x, double y) { return 1.0 / (1.0 + 400.0 * (x - y) * (x - y)); };
    CHECK_FALSE(pide::solver::cross_approximation(peaked, 400, 1e-12, 16).has_value());
}

TEST_CASE("solver: the low-rank path above rank 8 gives the general path's tables, its error in the estimate") {
    const Kernel gaussian = [](double x, double y) { return std::exp(-4.0 * (y - x) * (y - x)); };
    const pide::solver::Plant plant = plant_with(gaussian);
    pide::solver::SolveOptions dense;
    dense.allow_low_rank = false;
    const auto general = pide::solver::solve(plant, 160, dense);
    const auto separable = pide::solver::solve(plant, 160);
    CHECK(general.rank() == 0);
    CHECK(separable.rank() > 8);
    CHECK(table_difference(general, separable) <= 1e-11);

    // A loose tolerance: the tables move by about the relative error of f, which the estimate carries.
    pide::solver::SolveOptions loose;
    loose.low_rank_tolerance = 1e-6;
    const auto truncated = pide::solver::solve(plant, 160, loose);
    CHECK(truncated.rank() >= 3);
    CHECK(truncated.rank() < separable.rank());
    const double f_error = truncated.approximation_error();
    const double moved = table_difference(general, truncated);
    CAPTURE(f_error);
    CAPTURE(moved);
    CHECK(f_error > 1e-9);
    CHECK(f_error <= 1e-6);
    CHECK(moved <= f_error);
    pide::solver::AutoOptions options;
    options.grid = 160;
    options.solve = loose;
    const pide::solver::AutoSolve automatic = pide::solver::solve_auto(plant, options);
    CHECK(automatic.error_estimate >= f_error);
}

TEST_CASE("solver: a solve without surfaces has the same tables and refuses the surfaces") {
    for (const bool low_rank : {true, false}) {
        CAPTURE(low_rank);
        pide::solver::SolveOptions full;
        full.allow_low_rank = low_rank;
        pide::solver::SolveOptions tables_only = full;
        tables_only.surfaces = false;
        const pide::solver::Plant plant = solver_test::paper_plant(2.0, 1.0);
        const auto with = pide::solver::solve(plant, 80, full);
        const auto without = pide::solver::solve(plant, 80, tables_only);
        CHECK(with.has_surfaces());
        CHECK_FALSE(without.has_surfaces());
        CHECK(table_difference(with, without) == 0.0);
        CHECK(with.max_abs() == without.max_abs());
        CHECK_THROWS_AS(without.k_node(0, 1), std::logic_error);
        CHECK_THROWS_AS(without.j(0.5, 0.5), std::logic_error);
    }
}
