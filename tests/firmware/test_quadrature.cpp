// Quadrature weights against exact integrals of polynomials, and measured
// orders of convergence: composite rules, the delay end correction (through
// the controller's outlet history), and the spatial integral.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "pide/delay_quadrature.hpp"
#include "pide/quadrature.hpp"
#include "pide/runtime_controller.hpp"

namespace {

using pide::Quadrature;

double composite(Quadrature rule, std::size_t intervals, double (*f)(double)) {
    const double h = 1.0 / static_cast<double>(intervals);
    double sum = 0.0;
    for (std::size_t i = 0; i <= intervals; ++i)
        sum += pide::quadrature::rule_weight(rule, intervals, i) * f(static_cast<double>(i) * h);
    return sum * h;
}

double observed_order(double coarse_error, double fine_error) { return std::log2(coarse_error / fine_error); }

double smooth(double x) { return std::exp(0.8 * x) * std::cos(2.0 * x); }
double smooth_integral() {  // \int_0^1 e^{0.8x} cos 2x dx
    auto primitive = [](double x) {
        return std::exp(0.8 * x) * (0.8 * std::cos(2.0 * x) + 2.0 * std::sin(2.0 * x)) / 4.64;
    };
    return primitive(1.0) - primitive(0.0);
}

}  // namespace

TEST_CASE("rules integrate polynomials exactly up to their degree for every interval count") {
    for (std::size_t n = 1; n <= 40; ++n) {
        CAPTURE(n);
        for (int degree = 0; degree <= 3; ++degree) {
            const double h = 1.0 / static_cast<double>(n);
            double trap = 0.0, simpson = 0.0, alt = 0.0;
            for (std::size_t i = 0; i <= n; ++i) {
                const double f = std::pow(static_cast<double>(i) * h, degree);
                trap += pide::quadrature::rule_weight(Quadrature::trapezoid, n, i) * f * h;
                simpson += pide::quadrature::rule_weight(Quadrature::simpson, n, i) * f * h;
                alt += pide::quadrature::rule_weight(Quadrature::simpson_alt, n, i) * f * h;
            }
            const double exact = 1.0 / (degree + 1);
            if (degree <= 1) CHECK(trap == doctest::Approx(exact).epsilon(1e-13));
            if (n >= 2) {
                CHECK(simpson == doctest::Approx(exact).epsilon(1e-13));
                CHECK(alt == doctest::Approx(exact).epsilon(1e-13));
            }
        }
    }
}

TEST_CASE("simpson_alt has a constant interior weight and classic Simpson alternates") {
    for (std::size_t i = 4; i <= 16; ++i) CHECK(pide::quadrature::rule_weight(Quadrature::simpson_alt, 20, i) == 1.0);
    CHECK(pide::quadrature::rule_weight(Quadrature::simpson, 20, 5) == doctest::Approx(4.0 / 3.0));
    CHECK(pide::quadrature::rule_weight(Quadrature::simpson, 20, 6) == doctest::Approx(2.0 / 3.0));
}

TEST_CASE("measured orders of the composite rules (even and odd interval counts)") {
    for (std::size_t n : {9, 10, 20, 41}) {
        CAPTURE(n);
        const double exact = smooth_integral();
        const double e_trap = std::fabs(composite(Quadrature::trapezoid, n, smooth) - exact);
        const double e_trap2 = std::fabs(composite(Quadrature::trapezoid, 2 * n, smooth) - exact);
        CHECK(observed_order(e_trap, e_trap2) == doctest::Approx(2.0).epsilon(0.05));
        for (Quadrature rule : {Quadrature::simpson, Quadrature::simpson_alt}) {
            // Odd and even n: 2n+1 keeps the parity of the finer count odd for the 3/8 panel.
            const double e1 = std::fabs(composite(rule, n, smooth) - exact);
            const double e2 = std::fabs(composite(rule, 2 * n + (n % 2), smooth) - exact);
            const double ratio_steps = static_cast<double>(2 * n + (n % 2)) / static_cast<double>(n);
            CHECK(std::log(e1 / e2) / std::log(ratio_steps) == doctest::Approx(4.0).epsilon(0.1));
        }
    }
}

TEST_CASE("Lagrange end pieces are exact for cubics") {
    const double nodes[4] = {-2.0, -1.0, 0.0, 0.37};
    for (int degree = 0; degree <= 3; ++degree) {
        double integral = 0.0;
        for (std::size_t i = 0; i < 4; ++i)
            integral += pide::quadrature::lagrange_integral(nodes, 4, i, 0.0, 0.37) * std::pow(nodes[i], degree);
        CHECK(integral == doctest::Approx(std::pow(0.37, degree + 1) / (degree + 1)).epsilon(1e-13));
        double value = 0.0;
        for (std::size_t i = 0; i < 4; ++i)
            value += pide::quadrature::lagrange_value(nodes, 4, i, -0.4) * std::pow(nodes[i], degree);
        CHECK(value == doctest::Approx(std::pow(-0.4, degree)).epsilon(1e-13));
    }
}

namespace {

// Kernel and outlet signal with a closed-form delay integral:
// \int_0^D (1/D) G(lag) u(1, -lag) dlag with G(s) = 1 + s, u(1, t) = cos(w t).
constexpr double kOmega = 3.0;
double outlet_signal(double t) { return std::cos(kOmega * t); }
double exact_outlet_integral(double delay) {
    // \int_0^D (1 + s) cos(w s) ds
    const double w = kOmega;
    const double value = (1.0 + delay) * std::sin(w * delay) / w + (std::cos(w * delay) - 1.0) / (w * w);
    return value / delay;
}

// One step of a controller whose only nonzero table is g1 = G, with the outlet history preloaded exactly.
double outlet_integral_error(Quadrature rule, double delay, double period) {
    pide::RuntimeParameters p;
    p.period_s = period;
    p.state_delay_s = delay;
    p.input_delay_s = 0.5;
    p.sensor_count = 3;
    p.quadrature = rule;
    p.j1.assign(3, 0.0);
    const auto grid = pide::layout::delay_grid(delay, period);
    for (std::size_t m = 0; m < grid.node_count; ++m) p.g1.push_back(1.0 + pide::layout::lag_s(m, grid, period));
    p.j0.assign(pide::layout::delay_grid(p.input_delay_s, period).node_count, 0.0);
    pide::RuntimeController<double> c(p);
    c.preload([](std::size_t) { return 0.0; },
              [&](std::size_t lag) { return outlet_signal(-static_cast<double>(lag) * period); });
    const double samples[3] = {0.0, 0.0, outlet_signal(0.0)};
    return std::fabs(c.step(samples) - exact_outlet_integral(delay));
}

}  // namespace

TEST_CASE("delays that are not multiples of T keep the rule's order (end correction)") {
    // D/T = 10.3, 20.6, 41.2, 82.4, 164.8: a different end fraction at every level.
    const double delay = 1.0;
    const struct {
        Quadrature rule;
        double order;
    } expectations[] = {{Quadrature::simpson_alt, 4.0}, {Quadrature::simpson, 4.0}, {Quadrature::trapezoid, 2.0}};
    for (const auto& x : expectations) {
        CAPTURE(static_cast<int>(x.rule));
        double period = delay / 10.3;
        double previous = outlet_integral_error(x.rule, delay, period);
        double order_sum = 0.0;
        const int levels = 4;
        for (int level = 0; level < levels; ++level) {
            period /= 2.0;
            const double error = outlet_integral_error(x.rule, delay, period);
            const double order = observed_order(previous, error);
            CAPTURE(order);
            CHECK(order > x.order - 0.6);
            order_sum += order;
            previous = error;
        }
        CHECK(order_sum / levels == doctest::Approx(x.order).epsilon(0.1));
    }
}

TEST_CASE("input-history coefficients (with the implicit lag 0) integrate to the rule's order") {
    // sum_l c_l h(l T) against \int_0^D J(s) h(s) ds, J(s) = 2 - s, h(s) = exp(-s).
    auto error = [](Quadrature rule, double delay, double period) {
        const pide::DelayQuadrature q = pide::make_delay_quadrature(rule, delay, period);
        std::vector<double> table;
        for (std::size_t m = 0; m < q.grid.node_count; ++m)
            table.push_back(2.0 - pide::layout::lag_s(m, q.grid, period));
        double sum = 0.0;
        for (std::size_t l = 0; l < q.history_length; ++l)
            sum +=
                pide::delay_coefficient(q, period, 1.0, table.data(), l) * std::exp(-static_cast<double>(l) * period);
        const double exact = 2.0 * (1.0 - std::exp(-delay)) - (1.0 - std::exp(-delay) * (1.0 + delay));
        return std::fabs(sum - exact);
    };
    for (double delay : {0.73, 1.0}) {
        double period = 0.05;
        double e_alt = error(Quadrature::simpson_alt, delay, period);
        double e_trap = error(Quadrature::trapezoid, delay, period);
        for (int level = 0; level < 3; ++level) {
            period /= 2.0;
            const double a = error(Quadrature::simpson_alt, delay, period);
            const double t = error(Quadrature::trapezoid, delay, period);
            CAPTURE(delay);
            CHECK(observed_order(e_alt, a) == doctest::Approx(4.0).epsilon(0.15));
            CHECK(observed_order(e_trap, t) == doctest::Approx(2.0).epsilon(0.1));
            e_alt = a;
            e_trap = t;
        }
    }
}

TEST_CASE("spatial integral from point sensors converges at the rule's order") {
    // One step with g1 = j0 = 0: U = \int_0^1 J(1,y) u(y) dy, J = 1 + y^2, u = sin(2y) + 1.
    auto error = [](Quadrature rule, std::size_t sensors) {
        pide::RuntimeParameters p;
        p.period_s = 1.0;  // no reconstruction: T > dy
        p.state_delay_s = 1.0;
        p.input_delay_s = 1.0;
        p.sensor_count = sensors;
        p.quadrature = rule;
        std::vector<double> samples;
        for (std::size_t j = 0; j < sensors; ++j) {
            const double y = static_cast<double>(j) / static_cast<double>(sensors - 1);
            p.j1.push_back(1.0 + y * y);
            samples.push_back(std::sin(2.0 * y) + 1.0);
        }
        p.g1.assign(2, 0.0);
        p.j0.assign(2, 0.0);
        pide::RuntimeController<double> c(p);
        // \int_0^1 (1+y^2)(sin 2y + 1) dy
        const double exact = 4.0 / 3.0 + (1.0 - std::cos(2.0)) / 2.0 +
                             (-std::cos(2.0) / 2.0 + std::sin(2.0) / 2.0 + std::cos(2.0) / 4.0 - 0.25);
        return std::fabs(c.step(samples.data()) - exact);
    };
    CHECK(observed_order(error(Quadrature::simpson_alt, 17), error(Quadrature::simpson_alt, 33)) ==
          doctest::Approx(4.0).epsilon(0.1));
    CHECK(observed_order(error(Quadrature::simpson, 17), error(Quadrature::simpson, 33)) ==
          doctest::Approx(4.0).epsilon(0.1));
    CHECK(observed_order(error(Quadrature::trapezoid, 17), error(Quadrature::trapezoid, 33)) ==
          doctest::Approx(2.0).epsilon(0.05));
}
