// The paper's two cases against the independently computed reference values
// of docs/numerics.md section 3, at the automatically chosen grid.
#include <doctest/doctest.h>

#include <array>
#include <cmath>

#include "plants.hpp"

namespace {

using Row = std::array<double, 11>;  // at y or s = 0, 0.1, ..., 1

struct Reference {
    double input_delay_s, state_delay_s;
    Row j1, j0, g1;
};

const Reference kCaseI{1.0,
                       2.0,
                       {-3.566382, -3.600298, -3.592164, -3.531353, -3.404562, -3.194985, -2.881436, -2.437618,
                        -1.832048, -1.029956, 0.000000},
                       {-2.739920, -2.773090, -2.855519, -2.971925, -3.111332, -3.263759, -3.417683, -3.557310,
                        -3.658702, -3.683339, -3.566382},
                       {-3.743062, -3.665873, -3.607541, -3.536719, -3.411567, -3.215127, -3.609783, -3.344961,
                        -2.478985, -1.270324, 0.000000}};

const Reference kCaseII{2.0,
                        1.0,
                        {-9.488809, -10.121919, -10.656631, -11.062149, -11.296804, -11.300983, -10.987205, -10.227857,
                         -8.842743, -6.592563, -3.193109},
                        {-2.739920, -2.855519, -3.111332, -3.417683, -3.658702, -3.566382, -4.481252, -5.717613,
                         -7.106362, -8.424378, -9.488809},
                        {-6.667936, -6.224090, -5.818108, -5.444636, -5.096736, -4.766847, -4.447764, -4.133551,
                         -3.820274, -3.506451, -3.193109}};

// The reference values carry about 1e-5 of their own error.
constexpr double kTolerance = 1e-4;

void check_case(const Reference& reference) {
    const auto plant = solver_test::paper_plant(reference.input_delay_s, reference.state_delay_s);
    const pide::solver::AutoSolve result = pide::solver::solve_auto(plant);
    CHECK(result.reached_tolerance);
    CHECK(result.error_estimate <= 1e-5);
    CHECK(result.grid <= 1280);
    for (std::size_t k = 0; k < 11; ++k) {
        const double at = 0.1 * static_cast<double>(k);
        CAPTURE(at);
        CHECK(std::abs(result.solution.j1(at) - reference.j1[k]) <= kTolerance);
        CHECK(std::abs(result.solution.j0(at) - reference.j0[k]) <= kTolerance);
        CHECK(std::abs(result.solution.g1(at) - reference.g1[k]) <= kTolerance);
    }
}

}  // namespace

TEST_CASE("solver: paper case (i), D1 = 1, D2 = 2: tables match docs/numerics.md within 1e-4 at the automatic grid") {
    check_case(kCaseI);
}

TEST_CASE("solver: paper case (ii), D1 = 2, D2 = 1: tables match docs/numerics.md within 1e-4 at the automatic grid") {
    check_case(kCaseII);
}

TEST_CASE("solver: the Richardson estimate of the automatic grid is close to the true error") {
    // Against the reference values (error ~1e-5), at grids where the
    // discretisation error is well above that.
    for (std::size_t grid : {40u, 80u}) {
        const auto plant = solver_test::paper_plant(kCaseII.input_delay_s, kCaseII.state_delay_s);
        pide::solver::AutoOptions options;
        options.grid = grid;
        const pide::solver::AutoSolve result = pide::solver::solve_auto(plant, options);
        REQUIRE(result.grid == grid);
        double true_error = 0.0;
        for (std::size_t k = 0; k < 11; ++k) {
            const double at = 0.1 * static_cast<double>(k);
            true_error = std::max({true_error, std::abs(result.solution.j1(at) - kCaseII.j1[k]),
                                   std::abs(result.solution.j0(at) - kCaseII.j0[k]),
                                   std::abs(result.solution.g1(at) - kCaseII.g1[k])});
        }
        const double estimated = result.error_estimate * result.max_abs;
        CAPTURE(grid);
        CAPTURE(true_error);
        CAPTURE(estimated);
        CHECK(estimated >= 0.5 * true_error);
        CHECK(estimated <= 2.0 * true_error);
    }
}

TEST_CASE("solver: a fixed grid that cannot reach the tolerance is reported as such") {
    pide::solver::AutoOptions options;
    options.grid = 20;
    const pide::solver::AutoSolve result = pide::solver::solve_auto(solver_test::paper_plant(2.0, 1.0), options);
    CHECK(result.grid == 20);
    CHECK_FALSE(result.reached_tolerance);
    CHECK(result.error_estimate > 1e-5);
}

TEST_CASE("solver: the automatic grid respects max_grid and stops on non-finite kernels") {
    pide::solver::AutoOptions options;
    options.max_grid = 60;
    const pide::solver::AutoSolve capped = pide::solver::solve_auto(solver_test::paper_plant(2.0, 1.0), options);
    CHECK(capped.grid == 60);
    CHECK_FALSE(capped.reached_tolerance);

    options.max_grid = 24;
    CHECK(pide::solver::solve_auto(solver_test::paper_plant(2.0, 1.0), options).grid == 24);

    pide::solver::Plant broken = solver_test::paper_plant(1.0, 1.0);
    broken.c = [](double x) { return x > 0.5 ? std::nan("") : 0.0; };
    options.max_grid = 1280;
    const pide::solver::AutoSolve result = pide::solver::solve_auto(broken, options);
    CHECK_FALSE(result.reached_tolerance);
    CHECK_FALSE(result.solution.all_finite());
    CHECK(result.grid == 40);
}
