// The observer error dynamics
//     e_t = -e_x + \int_x^1 f(x,y) e(y,t) dy - p(x) e(1,t),   e(0,t) = 0
// vanish after t = 1 with the solved gain. The error is simulated here with its own
// scheme: a grid of N intervals, dt = dx = 1/N (exact transport), the trapezoid rule along
// the characteristics for the source and in y for the integral, implicit in the new level
// and swept from x = 1 down.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "plants.hpp"

namespace {

class ErrorSimulation {
public:
    ErrorSimulation(const pide::solver::Plant& plant, std::vector<double> gain_at_nodes)
        : n_(gain_at_nodes.size() - 1),
          h_(1.0 / static_cast<double>(n_)),
          p_(std::move(gain_at_nodes)),
          f_((n_ + 1) * (n_ + 1)),
          e_(n_ + 1),
          source_(n_ + 1) {
        for (std::size_t i = 0; i <= n_; ++i)
            for (std::size_t j = 0; j <= n_; ++j) f_[i * (n_ + 1) + j] = plant.f(x(i), x(j));
        for (std::size_t i = 0; i <= n_; ++i) e_[i] = std::sin(2.0 * std::numbers::pi * x(i)) + 0.5;
        for (std::size_t i = 0; i <= n_; ++i) source_[i] = integral(e_, i, true) - p_[i] * e_[n_];
    }

    void step() {
        std::vector<double> next(n_ + 1, 0.0), next_source(n_ + 1, 0.0);
        next[n_] = (e_[n_ - 1] + 0.5 * h_ * source_[n_ - 1]) / (1.0 + 0.5 * h_ * p_[n_]);
        next_source[n_] = -p_[n_] * next[n_];
        for (std::size_t i = n_ - 1; i >= 1; --i) {
            const double rest = integral(next, i, false) - p_[i] * next[n_];
            const double self = 0.5 * h_ * f_[i * (n_ + 1) + i];
            next[i] = (e_[i - 1] + 0.5 * h_ * (source_[i - 1] + rest)) / (1.0 - 0.5 * h_ * self);
            next_source[i] = rest + self * next[i];
        }
        next[0] = 0.0;
        next_source[0] = integral(next, 0, true) - p_[0] * next[n_];
        e_ = next;
        source_ = next_source;
    }

    double norm() const {
        double sum = 0.0;
        for (std::size_t i = 0; i <= n_; ++i) sum += (i == 0 || i == n_ ? 0.5 : 1.0) * e_[i] * e_[i];
        return std::sqrt(h_ * sum);
    }

private:
    double x(std::size_t i) const { return static_cast<double>(i) * h_; }
    /// h [f_ii e_i/2 (with_self) + sum_{i<j<N} f_ij e_j + f_iN e_N/2] (0 for i = N).
    double integral(const std::vector<double>& e, std::size_t i, bool with_self) const {
        if (i == n_) return 0.0;
        const double* row = f_.data() + i * (n_ + 1);
        double sum = 0.5 * row[n_] * e[n_] + (with_self ? 0.5 * row[i] * e[i] : 0.0);
        for (std::size_t j = i + 1; j < n_; ++j) sum += row[j] * e[j];
        return h_ * sum;
    }

    std::size_t n_;
    double h_;
    std::vector<double> p_, f_, e_, source_;
};

struct ErrorNorms {
    double start, at_1_1, at_3;
};

/// gain_refinement: the gain is solved on grid * gain_refinement intervals (0: p = 0).
ErrorNorms simulate(const pide::solver::Plant& plant, std::size_t grid, std::size_t gain_refinement) {
    std::vector<double> p(grid + 1, 0.0);
    if (gain_refinement > 0) {
        const pide::solver::ObserverGain gain = pide::solver::solve_observer_gain(plant, grid * gain_refinement);
        for (std::size_t i = 0; i <= grid; ++i) p[i] = gain.injection_node(i * gain_refinement);
    }
    ErrorSimulation simulation(plant, p);
    ErrorNorms norms{simulation.norm(), 0.0, 0.0};
    for (std::size_t k = 1; k <= 3 * grid; ++k) {
        simulation.step();
        if (10 * k == 11 * grid) norms.at_1_1 = simulation.norm();
    }
    norms.at_3 = simulation.norm();
    return norms;
}

}  // namespace

TEST_CASE("observer error dynamics: zero after t = 1 up to a second-order residual (paper's f)") {
    const pide::solver::Plant plant = solver_test::paper_plant(1.0, 2.0);
    std::vector<double> residual;
    for (std::size_t grid : {50, 100, 200}) {
        const ErrorNorms norms = simulate(plant, grid, 1);
        const ErrorNorms fine_gain = simulate(plant, grid, 4);
        MESSAGE("N = " << grid << ": ||e(0)|| = " << norms.start << ", ||e(1.1)|| = " << norms.at_1_1 << ", ||e(3)|| = "
                       << norms.at_3 << "; gain on 4N: " << fine_gain.at_1_1 << ", " << fine_gain.at_3);
        // Gain and simulation errors are of the same size: the gain of grid 4N (error / 16) halves the residual.
        CHECK(fine_gain.at_1_1 <= 0.6 * norms.at_1_1);
        CHECK(fine_gain.at_1_1 >= 0.3 * norms.at_1_1);
        CHECK(norms.start == doctest::Approx(std::sqrt(0.75)).epsilon(1e-3));
        CHECK(norms.at_1_1 <= 1e-3 * norms.start);
        CHECK(norms.at_3 <= 1e-3 * norms.at_1_1);
        residual.push_back(norms.at_1_1);
    }
    for (std::size_t k = 1; k < residual.size(); ++k) {
        const double order = std::log2(residual[k - 1] / residual[k]);
        MESSAGE("order of the residual at t = 1.1: " << order);
        CHECK(order >= 1.8);
    }
}

TEST_CASE("observer error dynamics: without the injection the error does not vanish") {
    const ErrorNorms norms = simulate(solver_test::paper_plant(1.0, 2.0), 100, 0);
    MESSAGE("p = 0: ||e(1.1)|| = " << norms.at_1_1 << ", ||e(3)|| = " << norms.at_3);
    CHECK(norms.at_1_1 >= 0.5);
    CHECK(norms.at_3 >= norms.at_1_1);
}
