// The observer gain P: observed order under refinement, a power-series solution
// for a polynomial f, the reflection onto the K equation solved by the existing
// K march, and dense against separable paths.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "plants.hpp"

namespace {

using pide::solver::ObserverGain;
using pide::solver::ObserverGainOptions;

/// max |P_a - P_b| over the nodes of a grid of `intervals` (a divisor of both grids).
double max_node_difference(const ObserverGain& a, const ObserverGain& b, std::size_t intervals) {
    const std::size_t step_a = a.grid() / intervals, step_b = b.grid() / intervals;
    double largest = 0.0;
    for (std::size_t j = 0; j <= intervals; ++j)
        for (std::size_t i = 0; i <= j; ++i)
            largest = std::max(largest,
                               std::abs(a.kernel_node(i * step_a, j * step_a) - b.kernel_node(i * step_b, j * step_b)));
    return largest;
}

/// P(x, y) = Pi(x, y - x) = sum c[m][n] x^m (y-x)^n for f(x, th) = sum F[a][b] x^a th^b. With
/// eta = y - x the equation reads
///     Pi_x(x, eta) = -f(x, x + eta) + \int_0^eta f(x, x + s) Pi(x + s, eta - s) ds,   Pi(0, eta) = 0,
/// and the integral raises the total degree by at least one, so the coefficients of total
/// degree D follow from the right-hand side at degree D - 1 (c[0][n] = 0):
///     m c[m][n] = [x^{m-1} eta^n] RHS,
/// with \int_0^eta s^p (eta - s)^q ds = eta^{p+q+1} p! q! / (p+q+1)!.
class PolynomialObserverKernel {
public:
    PolynomialObserverKernel(const std::vector<std::vector<double>>& f, std::size_t degree) : degree_(degree) {
        const std::size_t top = 2 * degree + 8;
        binomial_.assign(top + 1, std::vector<double>(top + 1, 0.0));
        for (std::size_t n = 0; n <= top; ++n) {
            binomial_[n][0] = 1.0;
            for (std::size_t k = 1; k <= n; ++k)
                binomial_[n][k] = binomial_[n - 1][k - 1] + (k < n ? binomial_[n - 1][k] : 0.0);
        }
        // fhat(x, s) = f(x, x + s) = sum alpha[a][b] x^a s^b
        std::vector<std::vector<double>> alpha(top, std::vector<double>(top, 0.0));
        for (std::size_t a = 0; a < f.size(); ++a)
            for (std::size_t b = 0; b < f[a].size(); ++b)
                for (std::size_t k = 0; k <= b; ++k) alpha[a + k][b - k] += f[a][b] * binomial_[b][k];
        std::vector<std::vector<double>> rhs(degree + 2, std::vector<double>(degree + 2, 0.0));
        for (std::size_t a = 0; a <= degree && a < top; ++a)
            for (std::size_t b = 0; a + b <= degree && b < top; ++b) rhs[a][b] -= alpha[a][b];
        coefficient_.assign(degree + 1, std::vector<double>(degree + 1, 0.0));
        for (std::size_t total = 1; total <= degree; ++total) {
            for (std::size_t m = 1; m <= total; ++m) {
                const std::size_t n = total - m;
                coefficient_[m][n] = rhs[m - 1][n] / static_cast<double>(m);
            }
            for (std::size_t m = 1; m <= total; ++m) {
                const std::size_t n = total - m;
                const double c = coefficient_[m][n];
                if (c == 0.0) continue;
                for (std::size_t a = 0; a < top; ++a)
                    for (std::size_t b = 0; b < top; ++b) {
                        if (alpha[a][b] == 0.0) continue;
                        for (std::size_t p = 0; p <= m; ++p) {
                            const std::size_t x_power = a + p;
                            const std::size_t s_power = b + m - p;
                            const std::size_t eta_power = s_power + n + 1;
                            if (x_power + eta_power > degree) continue;
                            const double beta =
                                1.0 / (static_cast<double>(s_power + n + 1) * binomial_[s_power + n][n]);
                            rhs[x_power][eta_power] += alpha[a][b] * c * binomial_[m][p] * beta;
                        }
                    }
            }
        }
    }

    double operator()(double x, double y) const {
        const double eta = y - x;
        double sum = 0.0;
        for (std::size_t m = 0; m <= degree_; ++m) {
            double term = 0.0;
            for (std::size_t n = 0; m + n <= degree_; ++n)
                term += coefficient_[m][n] * std::pow(eta, static_cast<double>(n));
            sum += term * std::pow(x, static_cast<double>(m));
        }
        return sum;
    }

private:
    std::size_t degree_;
    std::vector<std::vector<double>> binomial_;
    std::vector<std::vector<double>> coefficient_;
};

// f(x, th) = 1.2 + 2 x - th + 1.5 x th - 0.8 th^2: not symmetric, so a swap of the arguments shows.
const std::vector<std::vector<double>> kPolynomialF = {{1.2, -1.0, -0.8}, {2.0, 1.5}};

double polynomial_f(double x, double th) { return 1.2 + 2.0 * x - th + 1.5 * x * th - 0.8 * th * th; }

double max_error_against(const ObserverGain& gain, const PolynomialObserverKernel& exact) {
    const std::size_t n = gain.grid();
    double largest = 0.0;
    for (std::size_t j = 0; j <= n; ++j)
        for (std::size_t i = 0; i <= j; ++i) {
            const double x = static_cast<double>(i) / static_cast<double>(n);
            const double y = static_cast<double>(j) / static_cast<double>(n);
            largest = std::max(largest, std::abs(gain.kernel_node(i, j) - exact(x, y)));
        }
    return largest;
}

}  // namespace

TEST_CASE("observer gain: the power series of the polynomial-f reference has converged") {
    const PolynomialObserverKernel low(kPolynomialF, 30), high(kPolynomialF, 44);
    double largest = 0.0, difference = 0.0;
    for (int j = 0; j <= 20; ++j)
        for (int i = 0; i <= j; ++i) {
            const double x = i / 20.0, y = j / 20.0;
            largest = std::max(largest, std::abs(high(x, y)));
            difference = std::max(difference, std::abs(high(x, y) - low(x, y)));
        }
    MESSAGE("max |P| = " << largest << ", series degree 30 vs 44: " << difference);
    CHECK(largest > 0.5);
    CHECK(difference <= 1e-14 * largest);
    // Hand checks of the first terms: P(x,x) = -\int_0^x f(s,s) ds, and P = -x f(0, eta) + O(x^2).
    const double x = 0.3;
    CHECK(high(x, x) == doctest::Approx(-(1.2 * x + 0.5 * x * x + 0.7 * x * x * x / 3.0)).epsilon(1e-13));
    CHECK(high(0.0, 0.7) == 0.0);
}

TEST_CASE("observer gain: second order against the power series (polynomial f, dense and separable)") {
    const PolynomialObserverKernel exact(kPolynomialF, 44);
    pide::solver::Plant plant;
    plant.f = polynomial_f;
    for (bool low_rank : {false, true}) {
        ObserverGainOptions options;
        options.allow_low_rank = low_rank;
        std::vector<double> errors;
        for (std::size_t grid : {40, 80, 160}) {
            const ObserverGain gain = pide::solver::solve_observer_gain(plant, grid, options);
            CHECK(gain.rank() == (low_rank ? 2u : 0u));
            errors.push_back(max_error_against(gain, exact));
        }
        const double order_1 = std::log2(errors[0] / errors[1]);
        const double order_2 = std::log2(errors[1] / errors[2]);
        MESSAGE("low rank " << low_rank << ": max error " << errors[0] << ", " << errors[1] << ", " << errors[2]
                            << " (N = 40, 80, 160), orders " << order_1 << ", " << order_2);
        CHECK(order_1 >= 1.9);
        CHECK(order_2 >= 1.9);
        CHECK(errors[2] <= 1e-4);
    }
}

TEST_CASE("observer gain: observed order from successive grids on the paper's f") {
    const pide::solver::Plant plant = solver_test::paper_plant(1.0, 2.0);
    for (bool low_rank : {false, true}) {
        ObserverGainOptions options;
        options.allow_low_rank = low_rank;
        std::vector<ObserverGain> gains;
        for (std::size_t grid : {40, 80, 160, 320})
            gains.push_back(pide::solver::solve_observer_gain(plant, grid, options));
        CHECK(gains.back().rank() == (low_rank ? 1u : 0u));
        std::vector<double> changes;
        for (std::size_t k = 1; k < gains.size(); ++k)
            changes.push_back(max_node_difference(gains[k], gains[k - 1], 40));
        for (std::size_t k = 1; k < changes.size(); ++k) {
            const double order = std::log2(changes[k - 1] / changes[k]);
            MESSAGE("low rank " << low_rank << ": changes " << changes[k - 1] << " -> " << changes[k] << ", order "
                                << order);
            CHECK(order >= 1.9);
            CHECK(order <= 2.1);
        }
        // p(0) = 0 (P(0, y) = 0) and p(1) = -P(1,1) = \int_0^1 f(s,s) ds = \int_0^1 exp(s + s^2) ds.
        const ObserverGain& fine = gains.back();
        CHECK(fine.injection_node(0) == 0.0);
        double diagonal_integral = 0.0;  // Simpson with 2000 intervals
        for (int k = 0; k <= 2000; ++k) {
            const double s = k / 2000.0;
            const double w = (k == 0 || k == 2000) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
            diagonal_integral += w * std::exp(s + s * s) / 6000.0;
        }
        CHECK(fine.injection(1.0) == doctest::Approx(diagonal_integral).epsilon(1e-5));
        MESSAGE("p(1) = " << fine.injection(1.0) << " (N = 320), p(0.5) = " << fine.injection(0.5));
    }
}

TEST_CASE(
    "observer gain: the reflection (x,y) -> (1-y,1-x) is the K equation with K(x,1) = 0, solved by "
    "pide::solver::solve") {
    // P(x,y) = Kt(1-y, 1-x), where Kt solves Kt_x + Kt_y = ft - \int Kt ft with ft(x,y) = f(1-y, 1-x)
    // and Kt(x,1) = 0: the K equation of a plant with c = 0 and D2 > 1. Same trapezoid
    // discretisation, so the two agree to rounding on the same grid.
    const pide::solver::Plant paper = solver_test::paper_plant(1.0, 2.0);
    pide::solver::Plant reflected;
    reflected.c = [](double) { return 0.0; };
    reflected.f = [f = paper.f](double x, double y) { return f(1.0 - y, 1.0 - x); };
    reflected.input_delay_s = 1.0;
    reflected.state_delay_s = 2.0;
    for (std::size_t grid : {17, 64}) {
        pide::solver::SolveOptions solve_options;
        solve_options.allow_low_rank = false;
        ObserverGainOptions options;
        options.allow_low_rank = false;
        const pide::solver::KernelSolution k = pide::solver::solve(reflected, grid, solve_options);
        const ObserverGain gain = pide::solver::solve_observer_gain(paper, grid, options);
        double largest = 0.0, difference = 0.0;
        for (std::size_t j = 0; j <= grid; ++j)
            for (std::size_t i = 0; i <= j; ++i) {
                largest = std::max(largest, std::abs(gain.kernel_node(i, j)));
                difference = std::max(difference, std::abs(gain.kernel_node(i, j) - k.k_node(grid - j, grid - i)));
            }
        MESSAGE("grid " << grid << ": max |P| " << largest << ", max |P - Kt(reflected)| " << difference);
        CHECK(largest > 1.0);
        CHECK(difference <= 1e-12 * largest);
    }
}

TEST_CASE("observer gain: separable and dense paths agree (paper's f, rank 1)") {
    const pide::solver::Plant plant = solver_test::paper_plant(2.0, 1.0);
    ObserverGainOptions dense;
    dense.allow_low_rank = false;
    const ObserverGain a = pide::solver::solve_observer_gain(plant, 96);
    const ObserverGain b = pide::solver::solve_observer_gain(plant, 96, dense);
    CHECK(a.rank() == 1);
    CHECK(b.rank() == 0);
    CHECK(a.all_finite());
    CHECK(max_node_difference(a, b, 96) <= 1e-11 * a.max_abs_injection());
}

TEST_CASE("observer gain: argument checks") {
    pide::solver::Plant plant;
    CHECK_THROWS_AS(pide::solver::solve_observer_gain(plant, 10), std::invalid_argument);
    plant.f = [](double, double) { return 1.0; };
    CHECK_THROWS_AS(pide::solver::solve_observer_gain(plant, 1), std::invalid_argument);
    CHECK_NOTHROW(pide::solver::solve_observer_gain(plant, 2));
}
