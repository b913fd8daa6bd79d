// The separable path: the factorisation itself, and tables equal to the
// general (dense) path.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>

#include "low_rank_error.hpp"
#include "plants.hpp"

namespace {

pide::solver::Plant rank_three_plant(double input_delay_s, double state_delay_s) {
    pide::solver::Plant plant = solver_test::wavy_plant(input_delay_s, state_delay_s);
    plant.f = [](double x, double y) { return 1.0 + 0.5 * x * y - 0.7 * x * x * std::cos(2.0 * y); };
    return plant;
}

}  // namespace

TEST_CASE("solver: low_rank_factor finds the rank of separable kernels and reproduces them") {
    const std::size_t grid = 64;
    struct Case {
        std::function<double(double, double)> f;
        std::size_t rank;
    };
    const Case cases[] = {
        {[](double x, double y) { return std::exp(x + y * y); }, 1},
        {[](double x, double y) { return 1.0 + 0.5 * x * y - 0.7 * x * x * std::cos(2.0 * y); }, 3},
        {[](double x, double y) { return std::sin(x + 2.0 * y); }, 2},
    };
    for (const Case& c : cases) {
        const auto factors = pide::solver::low_rank_factor(c.f, grid, 1e-12);
        REQUIRE(factors.has_value());
        CHECK(factors->rank == c.rank);
        REQUIRE(factors->a.size() == factors->rank);
        REQUIRE(factors->b.size() == factors->rank);
        const auto [error, largest] = solver_test::low_rank_error(c.f, *factors, grid);
        CHECK(error <= 1e-12 * largest);
    }
}

TEST_CASE(
    "solver: low_rank_factor: zero kernel has rank 0, a non-separable kernel is refused, a loose tolerance truncates") {
    const auto zero = pide::solver::low_rank_factor([](double, double) { return 0.0; }, 32, 1e-12);
    REQUIRE(zero.has_value());
    CHECK(zero->rank == 0);

    const auto peaked = [](double x, double y) { return 1.0 / (1.0 + 25.0 * (x - y) * (x - y)); };
    CHECK_FALSE(pide::solver::low_rank_factor(peaked, 64, 1e-12).has_value());
    const auto growing = [](double x, double y) { return std::exp(3.0 * x * y); };  // rank ~10 at 1e-12
    CHECK_FALSE(pide::solver::low_rank_factor(growing, 64, 1e-12).has_value());
    const auto truncated = pide::solver::low_rank_factor(growing, 64, 1e-4);
    REQUIRE(truncated.has_value());
    CHECK(truncated->rank >= 2);
    CHECK(truncated->rank <= pide::solver::kMaxLowRank);
    const auto [error, largest] = solver_test::low_rank_error(growing, *truncated, 64);
    CHECK(error <= 1e-4 * largest);
    CHECK(error > 1e-12 * largest);
}

TEST_CASE("solver: the low-rank path gives the general path's tables to 1e-12") {
    struct Case {
        pide::solver::Plant plant;
        std::size_t rank;
    };
    const Case cases[] = {
        {solver_test::paper_plant(1.0, 2.0), 1},
        {solver_test::paper_plant(2.0, 1.0), 1},
        {rank_three_plant(1.73, 0.43), 3},
        {rank_three_plant(0.37, 1.61), 3},
    };
    for (const Case& c : cases) {
        CAPTURE(c.plant.input_delay_s);
        CAPTURE(c.plant.state_delay_s);
        pide::solver::SolveOptions dense;
        dense.allow_low_rank = false;
        const pide::solver::KernelSolution general = pide::solver::solve(c.plant, 120, dense);
        const pide::solver::KernelSolution separable = pide::solver::solve(c.plant, 120);
        CHECK(general.rank() == 0);
        CHECK(separable.rank() == c.rank);
        const double scale = general.max_abs();
        double table_difference = 0.0, surface_difference = 0.0;
        for (std::size_t k = 0; k <= 120; ++k) {
            const double at = static_cast<double>(k) / 120.0;
            table_difference =
                std::max({table_difference, std::abs(general.j1(at) - separable.j1(at)),
                          std::abs(general.j0(at) - separable.j0(at)), std::abs(general.g1(at) - separable.g1(at))});
            for (std::size_t i = 0; i <= k; ++i) {
                surface_difference =
                    std::max(surface_difference, std::abs(general.k_node(i, k) - separable.k_node(i, k)));
                surface_difference =
                    std::max(surface_difference, std::abs(general.j_node(i, k) - separable.j_node(i, k)));
            }
        }
        CAPTURE(table_difference);
        CHECK(table_difference <= 1e-12 * scale);
        CHECK(surface_difference <= 1e-12 * scale);
    }
}

TEST_CASE("solver: a kernel that is not separable takes the general path") {
    pide::solver::AutoOptions options;
    options.grid = 60;
    const pide::solver::AutoSolve result = pide::solver::solve_auto(solver_test::wavy_plant(1.2, 0.8), options);
    CHECK(result.rank == 0);
    CHECK(result.solution.rank() == 0);
}
