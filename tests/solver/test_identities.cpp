// Exact identities of docs/numerics.md section 3, for delays in every regime.
#include <doctest/doctest.h>

#include <algorithm>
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
            const pide::solver::KernelSolution solution = pide::solver::solve(plant, 50);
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
    CHECK_THROWS_AS(pide::solver::solve(solver_test::paper_plant(0.0, 1.0), 40), std::invalid_argument);
    CHECK_THROWS_AS(pide::solver::solve(solver_test::paper_plant(1.0, -1.0), 40), std::invalid_argument);
    CHECK_THROWS_AS(pide::solver::solve(solver_test::paper_plant(1.0, NAN), 40), std::invalid_argument);
    CHECK_THROWS_AS(pide::solver::solve(solver_test::paper_plant(1.0, 1.0), 3), std::invalid_argument);
    pide::solver::Plant no_f = solver_test::paper_plant(1.0, 1.0);
    no_f.f = nullptr;
    CHECK_THROWS_AS(pide::solver::solve(no_f, 40), std::invalid_argument);
}

TEST_CASE("solver: K(0,0) = Kn(0,0) = -\\int_0^1 f(t,t) dt (the diagonal characteristic from K(1,1) = 0)") {
    // Along the diagonal S = f, so the march is the trapezoid rule of g(t) = f(t,t):
    // K(0,0) = -\int g - h^2/12 (g'(1) - g'(0)) + O(h^4) (Euler-Maclaurin).
    for (bool wavy : {false, true}) {
        const auto plant = wavy ? solver_test::wavy_plant(1.37, 0.61) : solver_test::paper_plant(2.0, 1.0);
        auto g = [&](double t) { return plant.f(t, t); };
        constexpr std::size_t kIntervals = 2000;  // composite Simpson
        double integral = 0.0;
        for (std::size_t k = 0; k <= kIntervals; ++k) {
            const double t = static_cast<double>(k) / static_cast<double>(kIntervals);
            const double weight = (k == 0 || k == kIntervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
            integral += weight * g(t);
        }
        integral /= 3.0 * static_cast<double>(kIntervals);
        constexpr double kStep = 1e-4;  // one-sided second-order differences at the ends
        const double slope_end = (3.0 * g(1.0) - 4.0 * g(1.0 - kStep) + g(1.0 - 2.0 * kStep)) / (2.0 * kStep);
        const double slope_start = (-3.0 * g(0.0) + 4.0 * g(kStep) - g(2.0 * kStep)) / (2.0 * kStep);
        const std::size_t grid = 200;
        const double h = 1.0 / static_cast<double>(grid);
        const double expected = -integral - h * h / 12.0 * (slope_end - slope_start);

        const pide::solver::KernelSolution solution = pide::solver::solve(plant, grid);
        const std::vector<double> nominal = pide::solver::nominal_gain(plant, grid);
        CAPTURE(wavy);
        CHECK(std::abs(solution.k_node(0, 0) - expected) <= 1e-7 * std::abs(integral));
        CHECK(std::abs(nominal.front() - expected) <= 1e-7 * std::abs(integral));
        CHECK(std::abs(solution.k_node(0, 0) + integral) > 1e-6 * std::abs(integral));  // the h^2 term is seen
    }
}

TEST_CASE("solver: nominal gain of the paper's plant spans docs/numerics.md's range (-6.02 .. -2.74)") {
    const std::vector<double> nominal = pide::solver::nominal_gain(solver_test::paper_plant(1.0, 2.0), 200);
    REQUIRE(nominal.size() == 201);
    const auto [lowest, highest] = std::minmax_element(nominal.begin(), nominal.end());
    CHECK(std::abs(*lowest - (-6.02)) <= 5e-3);
    CHECK(std::abs(*highest - (-2.74)) <= 5e-3);
}
