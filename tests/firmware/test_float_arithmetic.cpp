// Float accuracy, in its two parts.
//
// Arithmetic: the float step against the exact value of the same law with the
// same float coefficients (exact_sum.hpp). A sum of float terms rounded at the
// scale of its terms is off by a few u = 2^-24 of the sum of |terms|; the
// tolerance here is 8u (about 4.8e-7, inside the 1e-6 goal), against 2.6u
// (sweep) and 4.2u (case (i), 4010 taps) measured; the a priori worst case of
// the 8-lane sum is about (taps/8 + 5) u. The output stage is exact without a
// filter ((1 - a) U_{k-1} + a U_cmd with a = 1), so a large past input does
// not leak into a small present one (the transient case).
//
// Representation: the float coefficients and the implicit gain are the law's
// rounded once, |fl(c) - c| <= u |c|, so their exact sum is within 2u of the
// sum of |terms| of the law's value. Relative to |U| that bound is 2u times
// the condition number kappa = sum |terms| / |U|, which passes 1e-6 at
// kappa = 8.4; the sweep's data has steps with kappa up to 100, and there the
// coefficient rounding alone reaches about 1.7e-6 of |U| (printed). So 1e-6
// is held relative to the sum of |terms|; relative to |U| only where kappa is
// small.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "exact_sum.hpp"
#include "law_fixtures.hpp"
#include "pide/runtime_controller.hpp"

namespace {

const double kUnitRoundoff = std::ldexp(1.0, -24);
// Steps where |U| is below this fraction of the sum of |terms| are left out of
// the |U|-relative figures (that ratio grows without bound as U -> 0).
constexpr double kFloor = 1e-2;

std::size_t steps_for(const pide::RuntimeController<float>& controller) {
    return 3 * std::max({controller.outlet_tap_count(), controller.input_tap_count(),
                         controller.law_shape().spatial.history_rows}) +
           11;
}

exact_sum::Errors arithmetic_errors(const fixtures::Case& c) {
    const pide::RuntimeParameters p = fixtures::parameters(c);
    pide::RuntimeController<float> controller(p);
    return exact_sum::compare<float>(
        controller.law_tables(), [&](const float* s) { return controller.step(s); },
        [&](std::size_t j, std::size_t k) { return fixtures::sample(j, p.sensor_count, k, p.period_s); },
        steps_for(controller), kFloor);
}

}  // namespace

TEST_CASE("float step: arithmetic error below 8u of the sum of |terms| over the shape sweep") {
    double worst_terms = 0, worst_value = 0;
    for (const fixtures::Case& c : fixtures::shape_sweep()) {
        CAPTURE(c.sensors);
        CAPTURE(c.state_delay_s);
        CAPTURE(c.input_delay_s);
        const exact_sum::Errors e = arithmetic_errors(c);
        CHECK(e.of_terms < 8 * kUnitRoundoff);
        CHECK(e.steps_compared > 10);
        worst_terms = std::max(worst_terms, e.of_terms);
        worst_value = std::max(worst_value, e.of_value);
    }
    MESSAGE("float arithmetic: max error " << worst_terms / kUnitRoundoff << " u of sum |terms|, " << worst_value
                                           << " of |U| (|U| >= " << kFloor << " sum |terms|)");
}

TEST_CASE("float step: arithmetic error below 8u after a large transient, over the shape sweep") {
    // Samples 1000 x larger for the first 30 steps, then 1e-3 x: the past
    // input can be far above the present sum of |terms| after the switch.
    double worst = 0;
    for (const fixtures::Case& c : fixtures::shape_sweep()) {
        const pide::RuntimeParameters p = fixtures::parameters(c);
        pide::RuntimeController<float> controller(p);
        const exact_sum::Errors e = exact_sum::compare<float>(
            controller.law_tables(), [&](const float* s) { return controller.step(s); },
            [&](std::size_t j, std::size_t k) {
                return (k < 30 ? 1e3 : 1e-3) * fixtures::sample(j, p.sensor_count, k, p.period_s);
            },
            steps_for(controller), kFloor);
        CAPTURE(c.sensors);
        CAPTURE(c.state_delay_s);
        CAPTURE(c.input_delay_s);
        CHECK(e.of_terms < 8 * kUnitRoundoff);
        worst = std::max(worst, e.of_terms);
    }
    MESSAGE("float arithmetic after a transient: max error " << worst / kUnitRoundoff << " u of sum |terms|");
}

TEST_CASE("float step: arithmetic error below 8u with reconstruction and source correction") {
    for (auto [sensors, period] : {std::pair<std::size_t, double>{5, 0.05}, {4, 0.075}, {9, 0.01}}) {
        fixtures::Case c;
        c.sensors = sensors;
        c.period_s = period;
        c.reconstruct = true;
        c.source_correction = true;
        c.state_delay_s = 0.31;
        c.input_delay_s = 0.17;
        CAPTURE(sensors);
        CHECK(arithmetic_errors(c).of_terms < 8 * kUnitRoundoff);
    }
}

TEST_CASE("float coefficients: within 2u of the sum of |terms| of the double law") {
    double worst_terms = 0, worst_value = 0;
    for (const fixtures::Case& c : fixtures::shape_sweep()) {
        const pide::RuntimeParameters p = fixtures::parameters(c);
        pide::RuntimeController<float> single(p);
        const pide::RuntimeController<double> exact(p);
        std::vector<std::vector<float>> samples;
        std::vector<float> applied;
        for (std::size_t k = 0; k < steps_for(single); ++k) {
            samples.emplace_back(p.sensor_count);
            for (std::size_t j = 0; j < p.sensor_count; ++j)
                samples.back()[j] = static_cast<float>(fixtures::sample(j, p.sensor_count, k, p.period_s));
            applied.push_back(single.step(samples.back().data()));
            // Both sums exact, on the same record: only the coefficients differ.
            const exact_sum::Value rounded = exact_sum::law_value(single.law_tables(), samples, applied, k);
            const exact_sum::Value law = exact_sum::law_value(exact.law_tables(), samples, applied, k);
            const double error = std::fabs(static_cast<double>(rounded.u - law.u));
            const double value = std::fabs(static_cast<double>(law.u));
            worst_terms = std::max(worst_terms, error / static_cast<double>(law.sum_of_terms));
            if (value >= kFloor * static_cast<double>(law.sum_of_terms))
                worst_value = std::max(worst_value, error / value);
        }
    }
    MESSAGE("float coefficients: " << worst_terms / kUnitRoundoff << " u of sum |terms|, " << worst_value
                                   << " of |U| (|U| >= " << kFloor << " sum |terms|)");
    CHECK(worst_terms <= 2 * kUnitRoundoff);  // u from the coefficients, u from the implicit gain
}
