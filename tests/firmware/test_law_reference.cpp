// The step against the independent long-double evaluation (reference_law.hpp),
// over shapes that hit every tail of the 8-lane dot product (history lengths of
// every residue mod 8) and, by running several times the longest history, every
// ring split position. Errors are relative to the sum of |terms| of the law and,
// on steps where |U| is at least kNotTiny of that sum, relative to |U| itself.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

#include "gains_double_frac.hpp"
#include "gains_double_recon_frac.hpp"
#include "gains_float_recon.hpp"
#include "gains_float_trap.hpp"
#include "law_fixtures.hpp"
#include "pide/controller.hpp"
#include "pide/runtime_controller.hpp"

namespace {

using fixtures::Case;
using pide::Quadrature;

// |U| below this fraction of the sum of |terms| counts as tiny (cancellation).
constexpr double kNotTiny = 1e-2;

struct Errors {
    double of_terms = 0.0;  ///< max |U - U_ref| / sum |terms|
    double of_value = 0.0;  ///< max |U - U_ref| / |U_ref| where |U_ref| >= kNotTiny sum |terms|
    bool single = false;    ///< float step
};

template <class Scalar, class Step>
Errors max_relative_error(const pide::RuntimeParameters& p, Step&& step, std::size_t steps) {
    reference::Law law(fixtures::reference_config(p));
    Errors worst;
    worst.single = std::is_same_v<Scalar, float>;
    std::vector<Scalar> samples(p.sensor_count);
    std::vector<reference::Real> exact_samples(p.sensor_count);
    for (std::size_t k = 0; k < steps; ++k) {
        for (std::size_t j = 0; j < p.sensor_count; ++j) {
            samples[j] = static_cast<Scalar>(fixtures::sample(j, p.sensor_count, k, p.period_s));
            exact_samples[j] = samples[j];
        }
        reference::Real scale = 0;
        const reference::Real expected = law.step(exact_samples, &scale);
        const Scalar got = step(samples.data());
        const reference::Real error = std::fabs(static_cast<reference::Real>(got) - expected);
        worst.of_terms = std::max(worst.of_terms, static_cast<double>(error / scale));
        if (std::fabs(expected) >= static_cast<reference::Real>(kNotTiny) * scale)
            worst.of_value = std::max(worst.of_value, static_cast<double>(error / std::fabs(expected)));
    }
    return worst;
}

// Float: the coefficients are the law's rounded to float, within 2u (u = 2^-24)
// of the sum of |terms| (test_float_arithmetic.cpp), so the bound is checked
// relative to that sum; relative to |U| it would be u times the condition
// number, unbounded as U -> 0.
double check_errors(const Errors& e, double bound) {
    CHECK(e.of_terms < bound);
    if (!e.single) CHECK(e.of_value < bound);
    return e.of_value;
}

template <class Scalar>
Errors runtime_error(const Case& c) {
    const pide::RuntimeParameters p = fixtures::parameters(c);
    pide::RuntimeController<Scalar> controller(p);
    const std::size_t longest = std::max(
        {controller.outlet_tap_count(), controller.input_tap_count(), controller.law_shape().spatial.history_rows});
    return max_relative_error<Scalar>(
        p, [&](const Scalar* s) { return controller.step(s); }, 3 * longest + 11);
}

}  // namespace

TEST_CASE("step matches the long-double law in double (1e-12) over many shapes") {
    for (const Case& c : fixtures::shape_sweep()) {
        CAPTURE(c.sensors);
        CAPTURE(c.state_delay_s);
        CAPTURE(c.input_delay_s);
        CAPTURE(static_cast<int>(c.rule));
        check_errors(runtime_error<double>(c), 1e-12);
    }
}

TEST_CASE("step matches the long-double law in float (1e-6) over many shapes") {
    double worst_of_value = 0.0;
    for (const Case& c : fixtures::shape_sweep()) {
        CAPTURE(c.sensors);
        CAPTURE(c.state_delay_s);
        CAPTURE(c.input_delay_s);
        CAPTURE(static_cast<int>(c.rule));
        worst_of_value = std::max(worst_of_value, check_errors(runtime_error<float>(c), 1e-6));
    }
    MESSAGE("float: max error relative to |U| (|U| >= " << kNotTiny << " sum |terms|): " << worst_of_value);
}

TEST_CASE("hold_midpoint: the sample means and the outlet's one-sided end against the record of inputs") {
    // Point sensors at T = dy (q = 1) and the reconstruction at dy = 4 T (q = 4); each run is
    // longer than three times the jump ring ((1 + D2)/T + 1 slots), with a preloaded past and
    // bad samples, whose held values must not be corrected twice.
    Case point;
    point.sensors = 11;
    point.period_s = 0.1;
    point.input_delay_s = 0.3;
    point.state_delay_s = 0.2;
    Case recon = point;
    recon.sensors = 6;
    recon.reconstruct = true;
    recon.period_s = 0.05;
    recon.input_delay_s = 0.15;
    recon.state_delay_s = 0.25;
    for (Case c : {point, recon}) {
        c.hold_midpoint = true;
        const pide::RuntimeParameters p = fixtures::parameters(c);
        pide::RuntimeController<double> controller(p);
        REQUIRE(controller.law_shape().jump_slots ==
                pide::layout::whole_periods(1.0 + c.state_delay_s, c.period_s) + controller.law_shape().spatial.factor);
        const auto past_input = [](std::size_t l) {
            return 0.3 * std::sin(0.7 * static_cast<double>(l)) + 0.01 * static_cast<double>(l % 3);
        };
        const auto past_outlet = [](std::size_t l) { return std::cos(0.4 * static_cast<double>(l)); };
        controller.preload(past_input, past_outlet);
        reference::Law law(fixtures::reference_config(p));
        law.input_preload = [&](std::size_t l) { return static_cast<reference::Real>(past_input(l)); };
        law.outlet_preload = [&](std::size_t l) { return static_cast<reference::Real>(past_outlet(l)); };
        std::vector<double> samples(p.sensor_count);
        std::vector<reference::Real> exact(p.sensor_count);
        double worst = 0.0;
        const std::size_t steps = 3 * controller.law_shape().jump_slots + 17;
        for (std::size_t k = 0; k < steps; ++k) {
            for (std::size_t j = 0; j < p.sensor_count; ++j) {
                samples[j] = fixtures::sample(j, p.sensor_count, k, p.period_s);
                if ((k * 7 + j) % 23 == 5) samples[j] = std::nan("");  // a sensor, sometimes the outlet
                exact[j] = samples[j];
            }
            reference::Real scale = 0;
            const reference::Real expected = law.step(exact, &scale);
            const double got = controller.step(samples.data());
            worst = std::max(worst, static_cast<double>(std::fabs(got - expected) / scale));
        }
        CAPTURE(c.sensors);
        CHECK(worst < 1e-12);
    }
}

TEST_CASE("delays shorter than a few periods down to below one period") {
    for (Quadrature rule : {Quadrature::simpson_alt, Quadrature::simpson, Quadrature::trapezoid}) {
        for (double d : {0.004, 0.01, 0.013, 0.02, 0.027, 0.035}) {
            Case c;
            c.rule = rule;
            c.sensors = 4;
            c.state_delay_s = d;
            c.input_delay_s = d * 0.9;
            CAPTURE(d);
            check_errors(runtime_error<double>(c), 1e-12);
        }
    }
}

TEST_CASE("reconstruction with whole and fractional dy/T against the node-by-node evaluation") {
    // dy/T = 5 (whole), 4.44 (fractional, linear time interpolation), 12.5.
    const std::pair<std::size_t, double> shapes[] = {{5, 0.05}, {4, 0.075}, {9, 0.01}, {3, 0.04}};
    for (auto [sensors, period] : shapes) {
        for (Quadrature rule : {Quadrature::simpson_alt, Quadrature::trapezoid, Quadrature::simpson}) {
            Case c;
            c.rule = rule;
            c.sensors = sensors;
            c.reconstruct = true;
            c.period_s = period;
            c.state_delay_s = 0.31;
            c.input_delay_s = 0.17;
            CAPTURE(sensors);
            CAPTURE(period);
            CHECK(fixtures::parameters(c).reconstruction_factor > 1);
            check_errors(runtime_error<double>(c), 1e-12);
            check_errors(runtime_error<float>(c), 1e-6);
        }
    }
}

TEST_CASE("reconstruction with the source-term correction against the reference applying the tables") {
    const std::pair<std::size_t, double> shapes[] = {{5, 0.05}, {4, 0.075}, {9, 0.01}};
    for (auto [sensors, period] : shapes) {
        for (Quadrature rule : {Quadrature::simpson_alt, Quadrature::trapezoid}) {
            Case c;
            c.rule = rule;
            c.sensors = sensors;
            c.reconstruct = true;
            c.source_correction = true;
            c.period_s = period;
            c.state_delay_s = 0.31;
            c.input_delay_s = 0.17;
            CAPTURE(sensors);
            CAPTURE(period);
            const pide::RuntimeParameters p = fixtures::parameters(c);
            REQUIRE(!p.outlet_correction.empty());
            pide::RuntimeController<double> controller(p);
            CHECK(controller.outlet_tap_count() == p.outlet_correction.size());  // D2 + dy > D2
            check_errors(runtime_error<double>(c), 1e-12);
            check_errors(runtime_error<float>(c), 1e-6);
        }
    }
}

TEST_CASE("output filter and saturation match the reference") {
    Case c;
    c.sensors = 6;
    c.filter_tau_s = 0.03;
    check_errors(runtime_error<double>(c), 1e-12);
    c.saturation = true;
    c.lo = -0.8;
    c.hi = 0.5;
    check_errors(runtime_error<double>(c), 1e-12);
    c.filter_tau_s = 0.0;
    check_errors(runtime_error<double>(c), 1e-12);
}

// Compile-time tables (pide::Controller) from headers that gains_gen generates
// at build time (data/gains_*.conf). The reference reads each header's own
// tables, so the solver's kernels serve as well as any closed form. What each
// case is there for:
static_assert(gains_double_recon_frac::source_correction && gains_double_recon_frac::output_filter_tau_s > 0.0 &&
              gains_double_recon_frac::saturation_enabled);
static_assert(gains_float_recon::reconstruction_factor > 1 && gains_double_frac::reconstruction_factor == 1);
static_assert(gains_float_trap::quadrature == Quadrature::trapezoid);
// Both sums against the reference: two headers with exponential sums, two with dot products.
static_assert(gains_double_frac::history_sums == pide::HistorySums::exponential &&
              gains_float_recon::history_sums == pide::HistorySums::exponential &&
              gains_double_recon_frac::history_sums == pide::HistorySums::direct &&
              gains_float_trap::history_sums == pide::HistorySums::direct);

namespace {

template <class Gains>
pide::RuntimeParameters parameters_of() {
    pide::RuntimeParameters p;
    p.j1.assign(Gains::j1.begin(), Gains::j1.end());
    p.g1.assign(Gains::g1.begin(), Gains::g1.end());
    p.j0.assign(Gains::j0.begin(), Gains::j0.end());
    p.source_correction = Gains::source_correction;
    p.spatial_correction.assign(Gains::spatial_correction.begin(), Gains::spatial_correction.end());
    p.outlet_correction.assign(Gains::outlet_correction.begin(), Gains::outlet_correction.end());
    p.jump_correction.assign(Gains::jump_correction.begin(), Gains::jump_correction.end());
    p.period_s = Gains::period_s;
    p.input_delay_s = Gains::input_delay_s;
    p.state_delay_s = Gains::state_delay_s;
    p.sensor_count = Gains::sensor_count;
    p.reconstruction_factor = Gains::reconstruction_factor;
    p.quadrature = Gains::quadrature;
    p.output_filter_tau_s = Gains::output_filter_tau_s;
    p.saturation_enabled = Gains::saturation_enabled;
    p.saturation_lo = Gains::saturation_lo;
    p.saturation_hi = Gains::saturation_hi;
    p.history_sums = Gains::history_sums;
    p.outlet_history_words = Gains::outlet_history_words;
    p.input_history_words = Gains::input_history_words;
    p.outlet_history_sums.assign(Gains::outlet_history_sums.begin(), Gains::outlet_history_sums.end());
    p.input_history_sums.assign(Gains::input_history_sums.begin(), Gains::input_history_sums.end());
    return p;
}

template <class Gains>
Errors compile_time_error() {
    using Scalar = typename Gains::Scalar;
    static pide::Controller<Gains> controller;
    controller.reset();
    const std::size_t steps = 3 * (controller.kOutletTapCount + controller.kInputTapCount) + 13;
    return max_relative_error<Scalar>(
        parameters_of<Gains>(), [&](const Scalar* s) { return controller.step(s); }, steps);
}

}  // namespace

TEST_CASE("pide::Controller with compile-time tables matches the reference") {
    check_errors(compile_time_error<gains_double_frac::Gains>(), 1e-12);
    check_errors(compile_time_error<gains_double_recon_frac::Gains>(), 1e-12);
    check_errors(compile_time_error<gains_float_recon::Gains>(), 1e-6);
    check_errors(compile_time_error<gains_float_trap::Gains>(), 1e-6);
}

TEST_CASE("compile-time and run-time tables give bit-identical steps") {
    using G = gains_double_recon_frac::Gains;
    pide::Controller<G> fixed;
    pide::RuntimeController<double> runtime(parameters_of<G>());
    for (std::size_t k = 0; k < 200; ++k) {
        std::array<double, G::sensor_count> s{};
        for (std::size_t j = 0; j < s.size(); ++j) s[j] = fixtures::sample(j, s.size(), k, G::period_s);
        const double a = fixed.step(s);
        const double b = runtime.step(s.data());
        REQUIRE(a == b);
    }
}
