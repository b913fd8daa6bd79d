// The FIR form of observer + law against an explicit observer and law written here:
// the same discretisation (trapezoid along the characteristics of the CFL-1 grid,
// trapezoid integral in y, the law's rule on the estimate), but each implicit time level
// is solved by fixed-point iteration instead of the sweep, and the law's weights are
// taken from the rule weights directly.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "pide/quadrature.hpp"
#include "plants.hpp"

namespace {

using pide::kernels::FirOptions;
using pide::kernels::KernelSolution;
using pide::kernels::ObserverGain;
using pide::kernels::OutletFir;

class ExplicitObserverLaw {
public:
    ExplicitObserverLaw(const pide::kernels::Plant& plant, const KernelSolution& solution, const ObserverGain& gain,
                        std::size_t grid, pide::Quadrature rule)
        : n_(grid), t_(1.0 / static_cast<double>(grid)) {
        d1_ = static_cast<std::size_t>(std::lround(plant.input_delay_s * static_cast<double>(n_)));
        d2_ = static_cast<std::size_t>(std::lround(plant.state_delay_s * static_cast<double>(n_)));
        const std::size_t ratio = gain.grid() / n_;
        for (std::size_t i = 0; i <= n_; ++i) {
            const double x = static_cast<double>(i) * t_;
            c_.push_back(plant.c(x));
            p_.push_back(gain.injection_node(i * ratio));
            spatial_.push_back(t_ * pide::quadrature::rule_weight(rule, n_, i) * solution.j1(x));
            for (std::size_t j = 0; j <= n_; ++j) f_.push_back(plant.f(x, static_cast<double>(j) * t_));
        }
        for (std::size_t l = 0; l <= d2_; ++l)
            outlet_.push_back(t_ * pide::quadrature::rule_weight(rule, d2_, l) *
                              solution.g1(1.0 - static_cast<double>(l) * t_ / plant.state_delay_s) / plant.state_delay_s);
        for (std::size_t l = 0; l <= d1_; ++l)
            input_.push_back(t_ * pide::quadrature::rule_weight(rule, d1_, l) *
                             solution.j0(static_cast<double>(l) * t_ / plant.input_delay_s));
        uh_.assign(n_ + 1, 0.0);
        source_.assign(n_ + 1, 0.0);
    }

    /// y_k and U_k given; returns the law's value at t_k (U_k in its lag-0 term).
    double advance(double y, double u) {
        ys_.push_back(y);
        us_.push_back(u);
        const std::size_t k = ys_.size() - 1;
        const double delayed = k >= d2_ ? ys_[k - d2_] : 0.0;
        const double inlet = k >= d1_ ? us_[k - d1_] : 0.0;
        std::vector<double> next = uh_;
        next[0] = inlet;
        std::vector<double> next_source(n_ + 1, 0.0);
        for (int iteration = 0; iteration < 200; ++iteration) {
            for (std::size_t i = 0; i <= n_; ++i) next_source[i] = source(next, i, y, delayed);
            double change = 0.0;
            for (std::size_t i = 1; i <= n_; ++i) {
                const double value = uh_[i - 1] + 0.5 * t_ * (source_[i - 1] + next_source[i]);
                change = std::max(change, std::abs(value - next[i]));
                next[i] = value;
            }
            if (change <= 1e-15 * (1.0 + std::abs(next[n_]))) break;
        }
        for (std::size_t i = 0; i <= n_; ++i) next_source[i] = source(next, i, y, delayed);
        uh_ = next;
        source_ = next_source;
        double value = 0.0;
        for (std::size_t i = 0; i <= n_; ++i) value += spatial_[i] * uh_[i];
        for (std::size_t l = 0; l <= d2_ && l <= k; ++l) value += outlet_[l] * ys_[k - l];
        for (std::size_t l = 0; l <= d1_ && l <= k; ++l) value += input_[l] * us_[k - l];
        return value;
    }

private:
    double source(const std::vector<double>& uh, std::size_t i, double y, double delayed) const {
        double integral = 0.0;
        for (std::size_t j = i; j <= n_; ++j) {
            const double weight = (j == i || j == n_) ? 0.5 : 1.0;
            if (i < n_) integral += weight * f_[i * (n_ + 1) + j] * uh[j];
        }
        return c_[i] * delayed + t_ * integral + p_[i] * (y - uh[n_]);
    }

    std::size_t n_, d1_ = 0, d2_ = 0;
    double t_;
    std::vector<double> c_, p_, f_, spatial_, outlet_, input_, uh_, source_, ys_, us_;
};

/// sum_l k_y[l] y_{k-l} + sum_l k_u[l] U_{k-l} (zero before step 0).
double fir_value(const OutletFir& fir, const std::vector<double>& y, const std::vector<double>& u, std::size_t k) {
    double value = 0.0;
    for (std::size_t l = 0; l < fir.k_y.size() && l <= k; ++l) value += fir.k_y[l] * y[k - l];
    for (std::size_t l = 0; l < fir.k_u.size() && l <= k; ++l) value += fir.k_u[l] * u[k - l];
    return value;
}

double abs_sum(const std::vector<double>& values) {
    double sum = 0.0;
    for (double v : values) sum += std::abs(v);
    return sum;
}

struct Setup {
    pide::kernels::Plant plant;
    KernelSolution solution;
    ObserverGain gain;
};

Setup setup(double d1, double d2, std::size_t observer_grid) {
    pide::kernels::Plant plant = solver_test::paper_plant(d1, d2);
    KernelSolution solution = pide::kernels::solve(plant, 160);
    ObserverGain gain = pide::kernels::solve_observer_gain(plant, 4 * observer_grid);
    return {plant, solution, gain};
}

void compare_with_explicit(double d1, double d2, pide::Quadrature rule, double tail_tolerance) {
    constexpr std::size_t kGrid = 50;
    const Setup s = setup(d1, d2, kGrid);
    FirOptions options;
    options.tail_tolerance = tail_tolerance;
    const OutletFir fir = pide::kernels::outlet_fir(s.solution, s.gain, 1.0 / kGrid, rule, options);
    REQUIRE(fir.observer_grid == kGrid);
    ExplicitObserverLaw reference(s.plant, s.solution, s.gain, kGrid, rule);

    std::mt19937_64 engine(7);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const std::size_t steps = 2 * (fir.k_y.size() + fir.k_u.size());
    std::vector<double> y(steps), u(steps);
    for (std::size_t k = 0; k < steps; ++k) {
        y[k] = uniform(engine);
        u[k] = uniform(engine);
    }
    const std::size_t start_up = std::max(fir.k_y.size(), fir.k_u.size());
    // |dropped taps| times max |input| = 1, plus rounding.
    const double bound = fir.y_window.dropped_tail * abs_sum(fir.k_y) + fir.u_window.dropped_tail * abs_sum(fir.k_u) + 1e-12;
    double largest = 0.0, difference = 0.0, start_difference = 0.0;
    for (std::size_t k = 0; k < steps; ++k) {
        const double expected = reference.advance(y[k], u[k]);
        const double error = std::abs(fir_value(fir, y, u, k) - expected);
        largest = std::max(largest, std::abs(expected));
        if (k >= start_up) difference = std::max(difference, error);
        else start_difference = std::max(start_difference, error);
    }
    MESSAGE("D1 = " << d1 << ", D2 = " << d2 << ", rule " << static_cast<int>(rule) << ", tail tolerance "
                    << tail_tolerance << ": windows " << fir.y_window.window_s << " s (" << fir.k_y.size() << " taps), "
                    << fir.u_window.window_s << " s (" << fir.k_u.size() << "), dropped " << fir.y_window.dropped_tail
                    << ", " << fir.u_window.dropped_tail << "; max |R| " << largest << ", max |R_fir - R| "
                    << difference << " after the start-up (bound " << bound << "), " << start_difference << " before");
    CHECK(largest > 0.5);
    CHECK(difference <= bound);
    CHECK(start_difference <= bound);
}

}  // namespace

TEST_CASE("outlet FIR: equals the explicit observer and law for random outlet and input sequences") {
    compare_with_explicit(1.0, 2.0, pide::Quadrature::trapezoid, 0.0);
    compare_with_explicit(2.0, 1.0, pide::Quadrature::trapezoid, 0.0);
    compare_with_explicit(1.0, 2.0, pide::Quadrature::simpson_alt, 0.0);
    compare_with_explicit(1.0, 2.0, pide::Quadrature::trapezoid, 1e-8);
    compare_with_explicit(2.0, 1.0, pide::Quadrature::simpson_alt, 1e-8);
}

TEST_CASE("outlet FIR: default windows are about 1 + D + 1, tails as reported") {
    constexpr std::size_t kGrid = 100;
    for (const auto& [d1, d2] : {std::pair{1.0, 2.0}, std::pair{2.0, 1.0}}) {
        const Setup s = setup(d1, d2, kGrid);
        const OutletFir fir = pide::kernels::outlet_fir(s.solution, s.gain, 1.0 / kGrid, pide::Quadrature::trapezoid);
        MESSAGE("D1 = " << d1 << ", D2 = " << d2 << ", T = 0.01: k_y " << fir.k_y.size() << " taps ("
                        << fir.y_window.window_s << " s, dropped " << fir.y_window.dropped_tail << "), k_u "
                        << fir.k_u.size() << " taps (" << fir.u_window.window_s << " s, dropped "
                        << fir.u_window.dropped_tail << "), implicit gain " << fir.implicit_gain);
        CHECK(fir.y_window.window_s >= 1.0 + d2 + 0.5);
        CHECK(fir.y_window.window_s <= 1.0 + d2 + 1.5);
        CHECK(fir.u_window.window_s >= 1.0 + d1 + 0.5);
        CHECK(fir.u_window.window_s <= 1.0 + d1 + 1.5);
        CHECK(fir.y_window.dropped_tail <= 1e-8);
        CHECK(fir.u_window.dropped_tail <= 1e-8);
        // Dropped: the tail beyond the cut, recomputed from the uncut response.
        FirOptions uncut;
        uncut.tail_tolerance = 0.0;
        const OutletFir full = pide::kernels::outlet_fir(s.solution, s.gain, 1.0 / kGrid, pide::Quadrature::trapezoid, uncut);
        REQUIRE(full.k_y.size() >= fir.k_y.size());
        double dropped = 0.0;
        for (std::size_t l = fir.k_y.size(); l < full.k_y.size(); ++l) dropped += std::abs(full.k_y[l]);
        CHECK(dropped / abs_sum(fir.k_y) == doctest::Approx(fir.y_window.dropped_tail).epsilon(1e-9));
        // Past 1 + D the response is the observer's discretisation residual.
        const std::size_t bulk = static_cast<std::size_t>(std::lround((1.0 + d2) * kGrid)) + 1;
        double tail_peak = 0.0;
        for (std::size_t l = bulk + 1; l < full.k_y.size(); ++l) tail_peak = std::max(tail_peak, std::abs(full.k_y[l]));
        MESSAGE("max |k_y| past 1 + D2: " << tail_peak << " of peak " << full.y_window.peak);
        CHECK(tail_peak <= 1e-3 * full.y_window.peak);
        // k_u[0] is the law's lag-0 input weight: T w_0 J(0, 0).
        CHECK(fir.k_u[0] == doctest::Approx(0.5 * s.solution.j0(0.0) / kGrid).epsilon(1e-12));
    }
}

TEST_CASE("outlet FIR: the library observer's advance() matches the explicit observer step by step") {
    constexpr std::size_t kGrid = 40;
    const Setup s = setup(2.0, 1.0, kGrid);
    pide::kernels::OutletObserver observer(s.solution, s.gain, 1.0 / kGrid, pide::Quadrature::simpson_alt);
    ExplicitObserverLaw reference(s.plant, s.solution, s.gain, kGrid, pide::Quadrature::simpson_alt);
    std::mt19937_64 engine(11);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    double difference = 0.0;
    for (int k = 0; k < 400; ++k) {
        const double y = uniform(engine), u = uniform(engine);
        difference = std::max(difference, std::abs(observer.advance(y, u) - reference.advance(y, u)));
    }
    CHECK(difference <= 1e-12);
}

TEST_CASE("outlet FIR: refused grids and delays") {
    const Setup s = setup(1.0, 2.0, 50);
    CHECK_THROWS_AS(pide::kernels::outlet_fir(s.solution, s.gain, 0.03, pide::Quadrature::trapezoid), std::invalid_argument);
    CHECK_THROWS_AS(pide::kernels::outlet_fir(s.solution, s.gain, 0.0, pide::Quadrature::trapezoid), std::invalid_argument);
    const Setup off = setup(1.005, 2.0, 50);
    CHECK_THROWS_AS(pide::kernels::outlet_fir(off.solution, off.gain, 0.02, pide::Quadrature::trapezoid), std::invalid_argument);
    const Setup other = setup(2.0, 1.0, 50);
    CHECK_THROWS_AS(pide::kernels::outlet_fir(s.solution, other.gain, 0.02, pide::Quadrature::trapezoid), std::invalid_argument);
    FirOptions negative;
    negative.tail_tolerance = -1.0;
    CHECK_THROWS_AS(pide::kernels::outlet_fir(s.solution, s.gain, 0.02, pide::Quadrature::trapezoid, negative), std::invalid_argument);
}
