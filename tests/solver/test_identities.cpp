// Exact identities of NOTES.md section 3, for delays in every regime.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "plants.hpp"

namespace {

struct Delays {
    double input_delay_s, state_delay_s;
};

// D1 < D2, D1 > D2, D1 > 1, D2 < 1, D2 < h, and delays that are not multiples of h.
constexpr Delays kDelays[] = {{1.0, 2.0}, {2.0, 1.0}, {0.37, 1.61}, {1.73, 0.43}, {3.2, 0.71}, {0.6, 0.013}};

}  // namespace

TEST_CASE("solver: J(0,1) = K(0,1) = F(0,1)/D2, G(0,0) = Gam(0) = F(0,0), J1(0) = J0(1), F(1,0) = 0") {
    for (const Delays& delays : kDelays) {
        for (bool wavy : {false, true}) {
            const auto plant = wavy ? solver_test::wavy_plant(delays.input_delay_s, delays.state_delay_s)
                                    : solver_test::paper_plant(delays.input_delay_s, delays.state_delay_s);
            const pide::kernels::KernelSolution solution = pide::kernels::solve(plant, 50);
            CAPTURE(delays.input_delay_s);
            CAPTURE(delays.state_delay_s);
            CAPTURE(wavy);
            const double scale = solution.max_abs();
            REQUIRE(scale > 0.1);
            CHECK(std::abs(solution.j(0.0, 1.0) - solution.k(0.0, 1.0)) <= 1e-13 * scale);
            CHECK(std::abs(solution.k(0.0, 1.0) - solution.f_kernel(0.0, 1.0) / delays.state_delay_s) <= 1e-12 * scale);
            CHECK(std::abs(solution.g(0.0, 0.0) - solution.f_kernel(0.0, 0.0)) <= 1e-13 * scale);
            CHECK(std::abs(solution.gamma(0.0) - solution.f_kernel(0.0, 0.0)) <= 1e-12 * scale);
            CHECK(solution.j1(0.0) == solution.j0(1.0));
            CHECK(std::abs(solution.f_kernel(1.0, 0.0)) <= 1e-14 * scale);
            // The boundary conditions themselves: G(0,y) = F(0,y) exactly; J(s,1) = G(s,1)/D2 on
            // the exact rows s = 0 and s = 1, up to the interpolation of Gam between levels.
            for (double at : {0.0, 1.0}) {
                CAPTURE(at);
                CHECK(std::abs(solution.j(at, 1.0) - solution.g(at, 1.0) / delays.state_delay_s) <= 1e-6 * scale);
            }
            for (double at : {0.0, 0.3, 0.5, 1.0}) {
                CAPTURE(at);
                CHECK(std::abs(solution.g(0.0, at) - solution.f_kernel(0.0, at)) <= 1e-13 * scale);
            }
            CHECK(solution.all_finite());
        }
    }
}

TEST_CASE("solver: solve rejects invalid arguments") {
    CHECK_THROWS_AS(pide::kernels::solve(solver_test::paper_plant(0.0, 1.0), 40), std::invalid_argument);
    CHECK_THROWS_AS(pide::kernels::solve(solver_test::paper_plant(1.0, -1.0), 40), std::invalid_argument);
    CHECK_THROWS_AS(pide::kernels::solve(solver_test::paper_plant(1.0, NAN), 40), std::invalid_argument);
    CHECK_THROWS_AS(pide::kernels::solve(solver_test::paper_plant(1.0, 1.0), 3), std::invalid_argument);
    pide::kernels::Plant no_f = solver_test::paper_plant(1.0, 1.0);
    no_f.f = nullptr;
    CHECK_THROWS_AS(pide::kernels::solve(no_f, 40), std::invalid_argument);
}
