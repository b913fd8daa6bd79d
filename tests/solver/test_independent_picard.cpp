// Plants with f != 0 and delays in every regime against an independent
// solve: successive approximation (Picard iteration) of the integral form of
// the kernel equations on a uniform (s, y) grid, with bilinear interpolation
// along the characteristics, iterated to a fixed point on grids 80 and 160.
// Nothing is shared with the solver. The independent solve converges slowly
// and irregularly (linear interpolation), so the test asks that its distance
// to the solver's tables shrinks under refinement and ends small.
//
//   K(x,y) = Kin(x + 1 - y) - \int_0^{1-y} S(x+t, y+t) dt,  Kin(a) = Fb(a + D2)/D2 (0 if a + D2 > 1)
//   S(x,y) = f(x,y) - \int_x^y K(x,th) f(th,y) dth
//   Fb(x)  = D2 \int_x^1 K(x,y) c(y) dy - D2 c(x)
//   J(s,y) = J(origin) + D1 \int_0^L I(s - t, y + D1 t) dt,  I(s,y) = \int_0^y J(s,th) f(th,y) dth
//            origin (0, y + D1 s), L = s            if y + D1 s <= 1:  J(origin) = K(0, y + D1 s)
//            origin (s - L, 1),   L = (1 - y)/D1    otherwise:         J(origin) = G(s - L, 1)/D2
//   G(s,1) = Fb(D2 - D1 s) if D1 s <= D2 (0 if D2 - D1 s > 1), else Gam(s - D2/D1)
//   Gam(s) = D2 \int_0^1 J(s,y) c(y) dy
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "plants.hpp"

namespace {

class PicardSolver {
public:
    PicardSolver(const pide::solver::Plant& plant, std::size_t n)
        : plant_(plant), n_(n), h_(1.0 / static_cast<double>(n)) {
        const std::size_t nodes = n + 1;
        k_.assign(nodes * nodes, 0.0);
        j_.assign(nodes * nodes, 0.0);
        fb_.assign(nodes, 0.0);
        gamma_.assign(nodes, 0.0);
        c_.resize(nodes);
        f_.resize(nodes * nodes);
        for (std::size_t i = 0; i < nodes; ++i) {
            c_[i] = plant.c(x(i));
            for (std::size_t j = 0; j < nodes; ++j) f_[i * nodes + j] = plant.f(x(i), x(j));
        }
        for (iterations_ = 0; iterations_ < 400; ++iterations_)
            if (sweep() < 1e-13) break;
    }

    std::size_t iterations() const { return iterations_; }
    double j1(std::size_t i) const { return j_[n_ * (n_ + 1) + i]; }
    double j0(std::size_t m) const { return j_[m * (n_ + 1)]; }
    double g1(double y) const {
        const double d1 = plant_.input_delay_s, d2 = plant_.state_delay_s;
        if (d2 * y >= d1) return fb_at(d2 * y - d1);
        return linear(gamma_, 1.0 - d2 * y / d1);
    }

private:
    double x(std::size_t i) const { return static_cast<double>(i) * h_; }
    double f(std::size_t i, std::size_t j) const { return f_[i * (n_ + 1) + j]; }
    double linear(const std::vector<double>& values, double at) const {
        const double t = std::clamp(at, 0.0, 1.0) * static_cast<double>(n_);
        const auto i = std::min(static_cast<std::size_t>(t), n_ - 1);
        const double w = t - static_cast<double>(i);
        return (1.0 - w) * values[i] + w * values[i + 1];
    }
    double fb_at(double at) const { return at > 1.0 + 1e-12 ? 0.0 : linear(fb_, at); }
    double g_top(double s) const {
        const double d1 = plant_.input_delay_s, d2 = plant_.state_delay_s;
        if (d1 * s <= d2) return fb_at(d2 - d1 * s);
        return linear(gamma_, s - d2 / d1);
    }
    double bilinear(const std::vector<double>& table, double s, double y) const {
        const double ts = std::clamp(s, 0.0, 1.0) * static_cast<double>(n_);
        const double ty = std::clamp(y, 0.0, 1.0) * static_cast<double>(n_);
        const auto a = std::min(static_cast<std::size_t>(ts), n_ - 1);
        const auto b = std::min(static_cast<std::size_t>(ty), n_ - 1);
        const double u = ts - static_cast<double>(a), v = ty - static_cast<double>(b);
        const std::size_t nodes = n_ + 1;
        return (1 - u) * (1 - v) * table[a * nodes + b] + u * (1 - v) * table[(a + 1) * nodes + b] +
               (1 - u) * v * table[a * nodes + b + 1] + u * v * table[(a + 1) * nodes + b + 1];
    }

    /// One Jacobi sweep of all equations; returns the largest change.
    double sweep() {
        const std::size_t nodes = n_ + 1;
        const double d1 = plant_.input_delay_s, d2 = plant_.state_delay_s;
        std::vector<double> source(nodes * nodes, 0.0), k_new(nodes * nodes, 0.0), fb_new(nodes, 0.0);
        for (std::size_t i = 0; i < nodes; ++i)
            for (std::size_t j = i; j < nodes; ++j) {
                double integral = 0.0;
                for (std::size_t m = i; m <= j; ++m)
                    integral += (m == i || m == j ? 0.5 : 1.0) * k_[i * nodes + m] * f(m, j);
                source[i * nodes + j] = f(i, j) - (j > i ? h_ * integral : 0.0);
            }
        for (std::size_t i = 0; i < nodes; ++i) {
            for (std::size_t j = i; j < nodes; ++j) {
                const double inflow_at = x(i) + 1.0 - x(j) + d2;
                const double inflow = inflow_at > 1.0 + 1e-12 ? 0.0 : linear(fb_, inflow_at) / d2;
                double integral = 0.0;
                for (std::size_t m = 0; m <= n_ - j; ++m)
                    integral += (m == 0 || m == n_ - j ? 0.5 : 1.0) * source[(i + m) * nodes + j + m];
                k_new[i * nodes + j] = inflow - (j < n_ ? h_ * integral : 0.0);
            }
            double integral = 0.0;
            for (std::size_t m = i; m <= n_; ++m)
                integral += (m == i || m == n_ ? 0.5 : 1.0) * k_[i * nodes + m] * c_[m];
            fb_new[i] = d2 * (i < n_ ? h_ * integral : 0.0) - d2 * c_[i];
        }

        std::vector<double> volterra(nodes * nodes, 0.0), j_new(nodes * nodes, 0.0), gamma_new(nodes, 0.0);
        for (std::size_t m = 0; m < nodes; ++m)
            for (std::size_t j = 1; j < nodes; ++j) {
                double integral = 0.0;
                for (std::size_t q = 0; q <= j; ++q)
                    integral += (q == 0 || q == j ? 0.5 : 1.0) * j_[m * nodes + q] * f(q, j);
                volterra[m * nodes + j] = h_ * integral;
            }
        for (std::size_t m = 0; m < nodes; ++m) {
            const double s = x(m);
            for (std::size_t j = 0; j < nodes; ++j) {
                const double y = x(j);
                double length = 0.0, origin = 0.0;
                if (y + d1 * s <= 1.0) {
                    length = s;
                    origin = linear_k0(y + d1 * s);
                } else {
                    length = (1.0 - y) / d1;
                    origin = g_top(s - length) / d2;
                }
                const auto pieces =
                    std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length * std::max(1.0, d1) / h_)));
                double integral = 0.0;
                for (std::size_t p = 0; p <= pieces; ++p) {
                    const double t = length * static_cast<double>(p) / static_cast<double>(pieces);
                    integral += (p == 0 || p == pieces ? 0.5 : 1.0) * bilinear(volterra, s - t, y + d1 * t);
                }
                j_new[m * nodes + j] = origin + d1 * integral * length / static_cast<double>(pieces);
            }
            double integral = 0.0;
            for (std::size_t j = 0; j < nodes; ++j)
                integral += (j == 0 || j == n_ ? 0.5 : 1.0) * j_[m * nodes + j] * c_[j];
            gamma_new[m] = d2 * h_ * integral;
        }

        double change = 0.0, scale = 1e-300;
        for (std::size_t k = 0; k < k_.size(); ++k) {
            change = std::max({change, std::abs(k_new[k] - k_[k]), std::abs(j_new[k] - j_[k])});
            scale = std::max({scale, std::abs(k_new[k]), std::abs(j_new[k])});
        }
        for (std::size_t k = 0; k < nodes; ++k)
            change = std::max({change, std::abs(fb_new[k] - fb_[k]), std::abs(gamma_new[k] - gamma_[k])});
        k_ = std::move(k_new);
        j_ = std::move(j_new);
        fb_ = std::move(fb_new);
        gamma_ = std::move(gamma_new);
        return change / scale;
    }

    double linear_k0(double y) const {
        const double t = std::clamp(y, 0.0, 1.0) * static_cast<double>(n_);
        const auto i = std::min(static_cast<std::size_t>(t), n_ - 1);
        const double w = t - static_cast<double>(i);
        return (1.0 - w) * k_[i] + w * k_[i + 1];
    }

    const pide::solver::Plant& plant_;
    std::size_t n_;
    double h_;
    std::size_t iterations_ = 0;
    std::vector<double> k_, j_, fb_, gamma_, c_, f_;
};

/// A smooth, non-separable plant (C^1 kernels, see solver_test::smooth_plant).
pide::solver::Plant smooth_dense_plant(double input_delay_s, double state_delay_s) {
    pide::solver::Plant plant = solver_test::smooth_plant(input_delay_s, state_delay_s);
    plant.f = [](double x, double y) { return 1.5 * x * (1.0 - y) / (1.0 + 2.0 * (x - y) * (x - y)); };
    return plant;
}

}  // namespace

TEST_CASE("solver: f != 0, delays never seen: tables equal an independent successive-approximation solve") {
    struct Delays {
        double input_delay_s, state_delay_s;
    };
    const Delays cases[] = {{1.37, 0.61}, {0.45, 1.73}, {2.6, 0.29}};
    for (const Delays& delays : cases) {
        const auto plant = smooth_dense_plant(delays.input_delay_s, delays.state_delay_s);
        CAPTURE(delays.input_delay_s);
        CAPTURE(delays.state_delay_s);
        pide::solver::SolveOptions dense;
        dense.allow_low_rank = false;
        const pide::solver::KernelSolution solution = pide::solver::solve(plant, 320, dense);
        REQUIRE(solution.rank() == 0);
        const double scale = solution.max_abs();
        REQUIRE(scale > 0.5);

        double distance[2] = {0.0, 0.0};
        const std::size_t grids[2] = {80, 160};
        for (std::size_t g = 0; g < 2; ++g) {
            const PicardSolver picard(plant, grids[g]);
            CHECK(picard.iterations() < 400);
            const std::size_t stride = grids[g] / 40;
            for (std::size_t k = 0; k <= 40; ++k) {
                const double at = static_cast<double>(k) / 40.0;
                distance[g] = std::max({distance[g], std::abs(solution.j1(at) - picard.j1(stride * k)),
                                        std::abs(solution.j0(at) - picard.j0(stride * k)),
                                        std::abs(solution.g1(at) - picard.g1(at))});
            }
        }
        CAPTURE(distance[0] / scale);
        CAPTURE(distance[1] / scale);
        CHECK(distance[1] <= 0.6 * distance[0]);  // converging to the same tables
        CHECK(distance[1] <= 5e-4 * scale);       // measured 0.9e-4 .. 3.1e-4
    }
}
