// The plant integrator against solutions known in closed form, and its measured order.
#include "pide/sim/plant.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace {

using pide::sim::KernelPath;
using pide::sim::Plant;
using pide::sim::PlantModel;

constexpr double pi = std::numbers::pi;

// Max over the nodes of |u_sim(x_i, t) - exact(x_i, t)|.
double max_error(const Plant& plant, const std::function<double(double, double)>& exact) {
    double worst = 0.0;
    const auto field = plant.field();
    for (std::size_t i = 0; i < field.size(); ++i) {
        const double x = static_cast<double>(i) / static_cast<double>(plant.grid());
        worst = std::fmax(worst, std::fabs(field[i] - exact(x, plant.time_s())));
    }
    return worst;
}

// Separable solution u = exp(lambda t) phi(x) with c = 0, f = k (constant):
// with s = 1 - x, Phi(s) = exp(lambda s/2) sin(w s), w^2 = k - lambda^2/4, phi = Phi'(s)
// solves lambda phi + phi' = k \int_x^1 phi dy.
struct ConstantKernelMode {
    double k = 6.0, lambda = 0.7;
    double w() const { return std::sqrt(k - lambda * lambda / 4.0); }
    double phi(double x) const {
        const double s = 1.0 - x;
        return std::exp(lambda * s / 2.0) * (lambda / 2.0 * std::sin(w() * s) + w() * std::cos(w() * s));
    }
    double u(double x, double t) const { return std::exp(lambda * t) * phi(x); }
};

// Separable solution with f = 0 and c chosen to make it exact:
// c(x) = (lambda phi + phi') exp(lambda D2) / phi(1), phi = cos(2 x) + 2.
struct DelayedOutletMode {
    double lambda = -0.4, d2 = 0.537;
    static double phi(double x) { return std::cos(2.0 * x) + 2.0; }
    static double dphi(double x) { return -2.0 * std::sin(2.0 * x); }
    double c(double x) const { return (lambda * phi(x) + dphi(x)) * std::exp(lambda * d2) / phi(1.0); }
    double u(double x, double t) const { return std::exp(lambda * t) * phi(x); }
};

double run_constant_kernel(std::size_t grid, KernelPath path) {
    const ConstantKernelMode mode;
    PlantModel model{[](double) { return 0.0; }, [&](double, double) { return mode.k; }, 1.0, 1.0};
    Plant plant(
        model, grid, [&](double x) { return mode.u(x, 0.0); }, [](double) { return 0.0; }, path);
    while (plant.time_s() < 1.5 - 1e-12) plant.step(mode.u(0.0, plant.time_s() + plant.step_s()));
    return max_error(plant, [&](double x, double t) { return mode.u(x, t); });
}

double run_delayed_outlet(std::size_t grid) {
    const DelayedOutletMode mode;
    PlantModel model{[&](double x) { return mode.c(x); }, [](double, double) { return 0.0; }, 1.0, mode.d2};
    Plant plant(
        model, grid, [&](double x) { return mode.u(x, 0.0); }, [&](double tau) { return mode.u(1.0, tau); });
    while (plant.time_s() < 2.0 - 1e-12) plant.step(mode.u(0.0, plant.time_s() + plant.step_s()));
    return max_error(plant, [&](double x, double t) { return mode.u(x, t); });
}

}  // namespace

TEST_CASE("sim: pure transport (c = f = 0) is an exact shift") {
    PlantModel model{[](double) { return 0.0; }, [](double, double) { return 0.0; }, 1.0, 1.0};
    const auto initial = [](double x) { return std::sin(2.0 * pi * x) + x * x; };
    const auto inlet = [](double t) { return std::cos(3.0 * t) - 1.0; };
    const auto exact = [&](double x, double t) { return x >= t ? initial(x - t) : inlet(t - x); };
    Plant plant(model, 64, initial, [](double) { return 0.0; });
    // t = 0.5: nodes x >= t still carry the initial field, the others the inlet.
    for (int n = 0; n < 32; ++n) plant.step(inlet(plant.time_s() + plant.step_s()));
    REQUIRE(plant.time_s() == doctest::Approx(0.5));
    CHECK(max_error(plant, exact) < 1e-13);
    CHECK(plant.value_at(0.75) == doctest::Approx(initial(0.25)).epsilon(1e-13));
    for (int n = 32; n < 100; ++n) plant.step(inlet(plant.time_s() + plant.step_s()));
    CHECK(max_error(plant, exact) < 1e-13);
}

TEST_CASE("sim: a held input's step is carried as a jump: the norm is exact on and off the nodes") {
    // c = f = 0, the inlet steps from 0 to 1 at t = 0.25 (a node time of N = 64), and the
    // plant is told: ||u||^2 at t = 0.5 is the length of [0, 0.25] where u = 1, exactly.
    PlantModel model{[](double) { return 0.0; }, [](double, double) { return 0.0; }, 1.0, 1.0};
    Plant plant(
        model, 64, [](double) { return 0.0; }, [](double) { return 0.0; });
    for (int n = 0; n < 32; ++n) {
        const double t = plant.time_s() + plant.step_s();
        plant.step(t >= 0.25 - 1e-12 ? 1.0 : 0.0, n == 15 ? 1.0 : 0.0);
    }
    CHECK(plant.value_at(0.25) == 1.0);  // the node on the jump holds the newer side
    CHECK(plant.l2_norm() * plant.l2_norm() == doctest::Approx(0.25).epsilon(1e-14));
    // Off the nodes: the step at t = 0.25 - 0.3 h, seen at the node time after it.
    Plant off(
        model, 64, [](double) { return 0.0; }, [](double) { return 0.0; });
    const double h = off.step_s();
    for (int n = 0; n < 32; ++n) off.step(n >= 15 ? 1.0 : 0.0, n == 15 ? 1.0 : 0.0, n == 15 ? 0.3 : 0.0);
    CHECK(off.l2_norm() * off.l2_norm() == doctest::Approx(0.25 + 0.3 * h).epsilon(1e-14));
}

TEST_CASE("sim: constant kernel mode: dense and low-rank paths are second order and agree") {
    const double e1 = run_constant_kernel(40, KernelPath::dense);
    const double e2 = run_constant_kernel(80, KernelPath::dense);
    const double e3 = run_constant_kernel(160, KernelPath::dense);
    MESSAGE("errors " << e1 << " " << e2 << " " << e3);
    CHECK(e3 < 1e-2);  // |u| reaches about 8 here
    CHECK(std::log2(e1 / e2) > 1.9);
    CHECK(std::log2(e2 / e3) > 1.9);
    CHECK(run_constant_kernel(80, KernelPath::low_rank) == doctest::Approx(e2).epsilon(1e-6));
}

TEST_CASE("sim: delayed outlet mode with a delay off the grid: second order") {
    const double e1 = run_delayed_outlet(40);
    const double e2 = run_delayed_outlet(80);
    const double e3 = run_delayed_outlet(160);
    MESSAGE("errors " << e1 << " " << e2 << " " << e3);
    CHECK(e3 < 1e-3);
    CHECK(std::log2(e1 / e2) > 1.9);
    CHECK(std::log2(e2 / e3) > 1.9);
}

TEST_CASE("sim: paper plant, dense and low-rank paths agree to rounding on every node (grids 203 and 400)") {
    const PlantModel model{[](double x) { return std::sin(pi * x); },
                           [](double x, double y) { return std::exp(x + y * y); }, 1.0, 2.0};
    for (const std::size_t grid : {std::size_t{203}, std::size_t{400}}) {
        CAPTURE(grid);
        const auto u0 = [](double x) { return std::sin(2.0 * pi * x); };
        const auto history = [](double tau) { return std::cos(1.5 * pi * (1.0 + tau / 2.0)); };
        Plant dense(model, grid, u0, history, KernelPath::dense);
        Plant low_rank(model, grid, u0, history, KernelPath::low_rank);
        REQUIRE(low_rank.kernel_rank() == 1);
        while (dense.time_s() < 3.0 - 1e-12) {
            dense.step(0.0);
            low_rank.step(0.0);
        }
        double scale = 0.0, worst = 0.0;
        for (std::size_t i = 0; i <= grid; ++i) {
            scale = std::fmax(scale, std::fabs(low_rank.field()[i]));
            worst = std::fmax(worst, std::fabs(dense.field()[i] - low_rank.field()[i]));
        }
        CHECK(scale > 0.1);
        CHECK(worst <= 1e-11 * scale);
    }
}

TEST_CASE("sim: the plant samples f only where it is used (y >= x), and finds low-rank factors from evaluations") {
    // Not finite below y = x - 0.5: the cross approximation gives up, the triangle is sampled.
    const PlantModel sqrt_kernel{[](double) { return 0.0; }, [](double x, double y) { return std::sqrt(y - x + 0.5); },
                                 1.0, 1.0};
    Plant triangle(
        sqrt_kernel, 200, [](double x) { return std::sin(pi * x); }, [](double) { return 0.0; });
    CHECK(triangle.kernel_rank() == 0);
    for (int n = 0; n < 50; ++n) triangle.step(0.0);
    CHECK(std::isfinite(triangle.l2_norm()));
    // A rank-two kernel is found as such from evaluations, and agrees with the dense path.
    const PlantModel rank_two{[](double) { return 0.0; },
                              [](double x, double y) { return std::exp(x) * std::cos(y) + x * x * y; }, 1.0, 1.0};
    Plant dense(
        rank_two, 300, [](double x) { return std::sin(pi * x); }, [](double) { return 0.0; }, KernelPath::dense);
    Plant low_rank(
        rank_two, 300, [](double x) { return std::sin(pi * x); }, [](double) { return 0.0; }, KernelPath::low_rank);
    CHECK(low_rank.kernel_rank() == 2);
    for (int n = 0; n < 300; ++n) {
        dense.step(0.0);
        low_rank.step(0.0);
    }
    CHECK(low_rank.l2_norm() == doctest::Approx(dense.l2_norm()).epsilon(1e-11));
}
