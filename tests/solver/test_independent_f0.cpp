// Plants with f = 0 against a solution derived by hand and computed here on a
// fine grid with its own simple quadrature (independent of the solver).
//
// With f = 0, K is constant along (x+s, y+s) and J along (s+s', y - D1 s'):
//     K(x,y) = Fb(x + 1 - y + D2)/D2      (0 when the argument exceeds 1)
//     Fb(x)  = \int_{x+D2}^{1} Fb(z) c(x + 1 + D2 - z) dz - D2 c(x)
//     J(s,y) = K(0, y + D1 s)             if y + D1 s <= 1
//            = G(s - (1-y)/D1, 1)/D2      otherwise
//     G(s,1) = Fb(D2 - D1 s) if D1 s <= D2 (0 when D2 - D1 s > 1), else Gam(s - D2/D1)
//     Gam(s) = D2 \int_0^1 J(s,y) c(y) dy
// Fb is marched from x = 1 down (it needs Fb on [x + D2, 1]), Gam from s = 0
// up (it needs Gam at s - D2/D1 and earlier). Both on 2000 intervals, linear
// interpolation, trapezoid rule. The nominal kernel: Kn(0,y) = phi(1 - y),
//     phi(a) = \int_a^1 phi(z) c(a + 1 - z) dz - c(a).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "plants.hpp"

namespace {

class FineReference {
public:
    FineReference(std::function<double(double)> c, double input_delay_s, double state_delay_s)
        : c_(std::move(c)), d1_(input_delay_s), d2_(state_delay_s), fb_(kFine + 1, 0.0), gamma_(kFine + 1, 0.0) {
        march_fb();
        march_gamma();
    }

    double fb(double x) const { return x > 1.0 + 1e-12 ? 0.0 : linear(fb_, std::max(x, 0.0)); }
    double k0(double y) const { return fb(1.0 - y + d2_) / d2_; }
    double g_top(double s) const {
        if (d1_ * s <= d2_) return fb(d2_ - d1_ * s);
        return linear(gamma_, s - d2_ / d1_);
    }
    double j(double s, double y) const {
        if (y + d1_ * s <= 1.0) return k0(y + d1_ * s);
        return g_top(s - (1.0 - y) / d1_) / d2_;
    }
    double j1(double y) const { return j(1.0, y); }
    double j0(double s) const { return j(s, 0.0); }
    double g1(double y) const {
        if (d2_ * y >= d1_) return fb(d2_ * y - d1_);
        return linear(gamma_, 1.0 - d2_ * y / d1_);
    }

    static constexpr std::size_t kFine = 2000;

private:
    static double linear(const std::vector<double>& values, double at) {
        const double t = std::clamp(at, 0.0, 1.0) * static_cast<double>(kFine);
        const auto i = std::min(static_cast<std::size_t>(t), kFine - 1);
        const double w = t - static_cast<double>(i);
        return (1.0 - w) * values[i] + w * values[i + 1];
    }

    void march_fb() {
        const double h = 1.0 / static_cast<double>(kFine);
        for (std::size_t i = kFine + 1; i-- > 0;) {
            const double x = static_cast<double>(i) * h;
            const double lower = x + d2_;
            double integral = 0.0;
            if (lower < 1.0) {
                // Trapezoid on [lower, 1] with nodes lower, then the fine nodes above it.
                auto integrand = [&](double z) { return fb(z) * c_(x + 1.0 + d2_ - z); };
                const auto first = static_cast<std::size_t>(std::ceil(lower / h - 1e-12));
                double previous_z = lower;
                double previous_value = integrand(lower);
                for (std::size_t m = first; m <= kFine; ++m) {
                    const double z = static_cast<double>(m) * h;
                    if (z <= previous_z) continue;
                    const double value = integrand(z);
                    integral += 0.5 * (z - previous_z) * (value + previous_value);
                    previous_z = z;
                    previous_value = value;
                }
            }
            fb_[i] = integral - d2_ * c_(x);
        }
    }

    void march_gamma() {
        const double h = 1.0 / static_cast<double>(kFine);
        constexpr std::size_t kSpace = 1000;
        for (std::size_t n = 0; n <= kFine; ++n) {
            const double s = static_cast<double>(n) * h;
            double integral = 0.0;
            for (std::size_t m = 0; m <= kSpace; ++m) {
                const double y = static_cast<double>(m) / static_cast<double>(kSpace);
                const double weight = (m == 0 || m == kSpace) ? 0.5 : 1.0;
                integral += weight * j(s, y) * c_(y);
            }
            gamma_[n] = d2_ * integral / static_cast<double>(kSpace);
        }
    }

    std::function<double(double)> c_;
    double d1_, d2_;
    std::vector<double> fb_, gamma_;
};

std::vector<double> nominal_reference(const std::function<double(double)>& c, std::size_t points) {
    constexpr std::size_t kFine = 4000;
    const double h = 1.0 / static_cast<double>(kFine);
    std::vector<double> phi(kFine + 1, 0.0);
    for (std::size_t i = kFine + 1; i-- > 0;) {
        const double a = static_cast<double>(i) * h;
        double integral = 0.0;
        for (std::size_t m = i + 1; m <= kFine; ++m) {
            const double z0 = static_cast<double>(m - 1) * h, z1 = static_cast<double>(m) * h;
            const double v0 = m - 1 == i ? 0.0 : phi[m - 1] * c(a + 1.0 - z0);  // phi(a) c(1): c(1) = 0
            integral += 0.5 * h * (v0 + phi[m] * c(a + 1.0 - z1));
        }
        phi[i] = integral - c(a);
    }
    std::vector<double> gain;
    for (std::size_t k = 0; k <= points; ++k) {
        const double y = static_cast<double>(k) / static_cast<double>(points);
        gain.push_back(phi[static_cast<std::size_t>(std::lround((1.0 - y) * static_cast<double>(kFine)))]);
    }
    return gain;
}

pide::solver::Plant no_f_plant(double input_delay_s, double state_delay_s) {
    pide::solver::Plant plant;
    // c'(0) = c'(1) = 0: the kernels are C^1 (no kinks that interpolation would smear).
    plant.c = [](double x) {
        const double s = std::sin(std::numbers::pi * x);
        return 3.0 * s * s * (1.0 + x);
    };
    plant.f = [](double, double) { return 0.0; };
    plant.input_delay_s = input_delay_s;
    plant.state_delay_s = state_delay_s;
    return plant;
}

}  // namespace

TEST_CASE("solver: f = 0: tables equal the hand-derived delay equations, delays in every regime") {
    struct Delays {
        double input_delay_s, state_delay_s;
    };
    // D1 > 1 > D2, D1 < 1 < D2, D2 < D1/3 (Gam fed back within one unit), D1 = D2; none a multiple of 1/160.
    const Delays cases[] = {{1.37, 0.61}, {0.45, 1.73}, {2.6, 0.29}, {0.83, 0.83}};
    for (const Delays& delays : cases) {
        const auto plant = no_f_plant(delays.input_delay_s, delays.state_delay_s);
        const FineReference reference(plant.c, delays.input_delay_s, delays.state_delay_s);
        pide::solver::AutoOptions options;
        options.grid = 160;
        const pide::solver::AutoSolve result = pide::solver::solve_auto(plant, options);
        CAPTURE(delays.input_delay_s);
        CAPTURE(delays.state_delay_s);
        const double scale = result.max_abs;
        REQUIRE(scale > 0.5);
        double worst = 0.0;
        for (std::size_t k = 0; k <= 50; ++k) {
            const double at = static_cast<double>(k) / 50.0;
            worst = std::max({worst, std::abs(result.solution.j1(at) - reference.j1(at)),
                              std::abs(result.solution.j0(at) - reference.j0(at)),
                              std::abs(result.solution.g1(at) - reference.g1(at))});
        }
        CAPTURE(worst);
        CAPTURE(result.error_estimate * scale);
        // Measured: 1e-7 .. 2e-5 of the table scale at N = 160.
        CHECK(worst <= 1e-4 * scale);
        // The Richardson estimate does not understate the true error.
        CHECK(worst <= 3.0 * result.error_estimate * scale + 1e-6 * scale);
    }
}

TEST_CASE("solver: f = 0: the nominal gain Kn(0,y) equals the hand-derived Volterra equation") {
    const auto plant = no_f_plant(1.0, 1.0);
    const std::vector<double> gain = pide::solver::nominal_gain(plant, 200);
    const std::vector<double> reference = nominal_reference(plant.c, 200);
    REQUIRE(gain.size() == 201);
    double worst = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < gain.size(); ++k) {
        worst = std::max(worst, std::abs(gain[k] - reference[k]));
        scale = std::max(scale, std::abs(reference[k]));
    }
    CAPTURE(worst);
    REQUIRE(scale > 0.5);
    CHECK(worst <= 1e-6 * scale);  // measured 5e-8
}
