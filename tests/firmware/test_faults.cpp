// Bad samples, the safe state, saturation, the output filter, preload and reset.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "law_fixtures.hpp"
#include "pide/runtime_controller.hpp"
#include "pide/status.hpp"

namespace {

using fixtures::Case;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> samples_at(std::size_t sensors, std::size_t k, double period) {
    std::vector<double> s(sensors);
    for (std::size_t j = 0; j < sensors; ++j) s[j] = fixtures::sample(j, sensors, k, period);
    return s;
}

Case fault_case() {
    Case c;
    c.sensors = 6;
    c.reconstruct = true;
    c.period_s = 0.05;  // dy = 0.2: R = 4
    c.state_delay_s = 0.33;
    c.input_delay_s = 0.21;
    return c;
}

}  // namespace

TEST_CASE("bad sensor samples are never stored: the last good value is used") {
    const Case c = fault_case();
    pide::RuntimeParameters p = fixtures::parameters(c);
    pide::RuntimeController<double> faulty(p);
    pide::RuntimeController<double> clean(p);  // fed with the substituted values
    std::vector<double> last_good = samples_at(c.sensors, 0, c.period_s);
    std::uint32_t expected_total = 0;
    for (std::size_t k = 0; k < 80; ++k) {
        std::vector<double> s = samples_at(c.sensors, k, c.period_s);
        std::vector<double> substituted = s;
        std::uint32_t bad = 0;
        if (k % 7 == 3) {
            s[1] = kNaN;
            s[3] = -kInf;
            bad = 2;
            substituted[1] = last_good[1];
            substituted[3] = last_good[3];
        }
        last_good = substituted;
        expected_total += bad;
        const double u = faulty.step(s.data());
        const double v = clean.step(substituted.data());
        CAPTURE(k);
        REQUIRE(std::isfinite(u));
        CHECK(u == v);
        const pide::StepStatus& st = faulty.last_status();
        CHECK(st.bad_samples == bad);
        CHECK(((st.flags & pide::kSensorSampleBad) != 0) == (bad > 0));
        CHECK((st.flags & pide::kOutletSampleBad) == 0);
        CHECK(st.total_bad_samples == expected_total);
    }
}

TEST_CASE("a run of bad outlet samples switches to the safe output and keeps histories consistent") {
    Case c = fault_case();
    pide::RuntimeParameters p = fixtures::parameters(c);
    p.max_bad_outlet_steps = 3;
    p.safe_output = 0.25;
    pide::RuntimeController<double> controller(p);
    reference::Law law(fixtures::reference_config(p));
    for (std::size_t k = 0; k < 120; ++k) {
        std::vector<double> s = samples_at(c.sensors, k, c.period_s);
        const bool outlet_bad = (k >= 20 && k < 30) || k == 50 || (k >= 70 && k < 72);
        if (outlet_bad) s.back() = (k % 2) ? kNaN : kInf;
        if (k == 25) s[0] = kNaN;
        std::vector<reference::Real> exact(s.begin(), s.end());
        const double u = controller.step(s.data());
        const double expected = static_cast<double>(law.step(exact));
        CAPTURE(k);
        REQUIRE(std::isfinite(u));
        CHECK(u == doctest::Approx(expected).epsilon(1e-12));
        const pide::StepStatus& st = controller.last_status();
        const bool safe = k >= 22 && k < 30;  // third consecutive bad outlet sample onwards
        CHECK(((st.flags & pide::kSafeOutput) != 0) == safe);
        CHECK(((st.flags & pide::kOutletSampleBad) != 0) == outlet_bad);
        if (safe) CHECK(u == 0.25);
    }
    CHECK(controller.last_status().total_safe_steps == 8);
    CHECK(controller.last_status().total_bad_samples == 10 + 1 + 2 + 1);
}

TEST_CASE("output is never NaN or infinite even when the command overflows") {
    Case c = fault_case();
    pide::RuntimeParameters p = fixtures::parameters(c);
    p.safe_output = -0.5;
    pide::RuntimeController<float> controller(p);
    std::vector<float> huge(c.sensors, 3e38f);
    const float u = controller.step(huge.data());
    CHECK(u == -0.5f);
    CHECK((controller.last_status().flags & pide::kCommandNotFinite) != 0);
    CHECK((controller.last_status().flags & pide::kSafeOutput) != 0);
}

TEST_CASE("saturation clips the applied value and the history holds it") {
    Case c = fault_case();
    c.saturation = true;
    c.lo = -0.3;
    c.hi = 0.2;
    pide::RuntimeParameters p = fixtures::parameters(c);
    pide::RuntimeController<double> controller(p);
    reference::Law law(fixtures::reference_config(p));
    std::size_t clipped = 0;
    for (std::size_t k = 0; k < 60; ++k) {
        std::vector<double> s = samples_at(c.sensors, k, c.period_s);
        const double u = controller.step(s.data());
        CHECK(u >= -0.3);
        CHECK(u <= 0.2);
        const bool flagged = (controller.last_status().flags & pide::kSaturated) != 0;
        if (flagged) {
            ++clipped;
            CHECK((u == -0.3 || u == 0.2));
        }
        CHECK(u == doctest::Approx(static_cast<double>(law.step(std::vector<reference::Real>(s.begin(), s.end()))))
                       .epsilon(1e-12));
    }
    CHECK(clipped > 5);
}

TEST_CASE("output filter: first-order step response in closed form") {
    // Only J(1,.) = 1: U_cmd = \int_0^1 1 * 1 dy = 1 for constant unit samples, so
    // U_k = 1 - (1 - a)^(k+1), a = T/(tau + T).
    pide::RuntimeParameters p;
    p.period_s = 0.01;
    p.output_filter_tau_s = 0.04;
    p.input_delay_s = 0.05;
    p.state_delay_s = 0.05;
    p.sensor_count = 9;
    p.j1.assign(9, 1.0);
    p.g1.assign(6, 0.0);
    p.j0.assign(6, 0.0);
    pide::RuntimeController<double> controller(p);
    const double a = 0.01 / 0.05;
    std::vector<double> ones(9, 1.0);
    for (int k = 0; k < 30; ++k) CHECK(controller.step(ones.data()) == doctest::Approx(1.0 - std::pow(1.0 - a, k + 1)));
}

TEST_CASE("reset restores the initial state and preload gives a bumpless start") {
    const Case c = fault_case();
    const pide::RuntimeParameters p = fixtures::parameters(c);
    pide::RuntimeController<double> controller(p);
    std::vector<double> first;
    for (std::size_t k = 0; k < 40; ++k) first.push_back(controller.step(samples_at(c.sensors, k, c.period_s).data()));
    controller.reset();
    for (std::size_t k = 0; k < 40; ++k)
        CHECK(controller.step(samples_at(c.sensors, k, c.period_s).data()) == first[k]);

    // Preloaded histories (the paper's v0, p0 shapes) against the reference fed the same past.
    auto input_past = [&](std::size_t lag) {
        return 0.02 * std::sin(3.14159 * (1.0 - 0.05 * static_cast<double>(lag) / 0.21));
    };
    auto outlet_past = [&](std::size_t lag) {
        return std::cos(1.5 * 3.14159 * (1.0 - 0.05 * static_cast<double>(lag) / 0.33));
    };
    controller.reset();
    std::size_t deepest_input_lag = 0, deepest_outlet_lag = 0;
    controller.preload(
        [&](std::size_t lag) {
            deepest_input_lag = std::max(deepest_input_lag, lag);
            return input_past(lag);
        },
        [&](std::size_t lag) {
            deepest_outlet_lag = std::max(deepest_outlet_lag, lag);
            return outlet_past(lag);
        });
    // State feedback reads its past only over the documented lags (here fewer input than outlet lags).
    REQUIRE(controller.input_tap_count() < controller.outlet_tap_count() - 1);
    CHECK(deepest_input_lag == controller.input_tap_count());
    CHECK(deepest_outlet_lag == controller.outlet_tap_count() - 1);
    CHECK(controller.last_applied() == input_past(1));
    reference::Law law(fixtures::reference_config(p));
    law.input_preload = [&](std::size_t lag) { return static_cast<reference::Real>(input_past(lag)); };
    law.outlet_preload = [&](std::size_t lag) { return static_cast<reference::Real>(outlet_past(lag)); };
    for (std::size_t k = 0; k < 40; ++k) {
        std::vector<double> s = samples_at(c.sensors, k, c.period_s);
        CHECK(controller.step(s.data()) ==
              doctest::Approx(static_cast<double>(law.step(std::vector<reference::Real>(s.begin(), s.end()))))
                  .epsilon(1e-12));
    }
}

TEST_CASE("run-time parameters are validated with a message naming the value") {
    pide::RuntimeParameters p = fixtures::parameters(fault_case());
    p.g1.pop_back();
    CHECK_THROWS_WITH_AS(pide::RuntimeController<double>{p}, doctest::Contains("g1 has"), std::invalid_argument);
    p = fixtures::parameters(fault_case());
    p.period_s = -1.0;
    CHECK_THROWS_WITH_AS(pide::RuntimeController<double>{p}, doctest::Contains("period_s = -1"), std::invalid_argument);
    fixtures::Case corrected;
    corrected.sensors = 5;
    corrected.period_s = 0.05;
    corrected.reconstruct = true;
    corrected.source_correction = true;
    p = fixtures::parameters(corrected);
    p.outlet_correction.pop_back();
    CHECK_THROWS_WITH_AS(pide::RuntimeController<double>{p}, doctest::Contains("outlet_correction has"),
                         std::invalid_argument);
    fixtures::Case points = fault_case();
    points.reconstruct = false;
    p = fixtures::parameters(points);
    REQUIRE(p.reconstruction_factor == 1);
    p.source_correction = true;
    CHECK_THROWS_WITH_AS(pide::RuntimeController<double>{p}, doctest::Contains("source_correction needs"),
                         std::invalid_argument);
    // An input delay below 1e-9 T leaves the input history without a lag.
    p = fixtures::parameters(fault_case());
    p.input_delay_s = 1e-12 * p.period_s;
    p.j0.assign(pide::layout::delay_grid(p.input_delay_s, p.period_s).node_count, 0.0);
    CHECK_THROWS_WITH_AS(pide::RuntimeController<double>{p}, doctest::Contains("input history has no lag"),
                         std::invalid_argument);
    // A gain that is finite in double but overflows float.
    p = fixtures::parameters(fault_case());
    p.g1[1] = 1e300;
    CHECK_NOTHROW(pide::RuntimeController<double>{p});
    CHECK_THROWS_WITH_AS(pide::RuntimeController<float>{p}, doctest::Contains("overflows the controller's scalar"),
                         std::invalid_argument);
}

TEST_CASE("bad-outlet run counter saturates instead of wrapping") {
    // Exhaustive in 8 bits against min(x + 1, 255) * take, then the 32-bit ends.
    for (unsigned x = 0; x < 256; ++x)
        for (unsigned take = 0; take < 2; ++take) {
            const unsigned expected = (x == 255u ? 255u : x + 1u) * take;
            CHECK(pide::detail::saturating_increment_or_zero(static_cast<std::uint8_t>(x),
                                                             static_cast<std::uint8_t>(take)) == expected);
        }
    using pide::detail::saturating_increment_or_zero;
    CHECK(saturating_increment_or_zero<std::uint32_t>(UINT32_MAX - 1u, 1u) == UINT32_MAX);
    CHECK(saturating_increment_or_zero<std::uint32_t>(UINT32_MAX, 1u) == UINT32_MAX);
    CHECK(saturating_increment_or_zero<std::uint32_t>(UINT32_MAX, 0u) == 0u);
    CHECK(saturating_increment_or_zero<std::uint32_t>(0x7FFFFFFFu, 1u) == 0x80000000u);
}

TEST_CASE("branch-free clamp orders values as the reals and leaves NaN alone") {
    const float values[] = {
        -std::numeric_limits<float>::infinity(), -3e38f, -2.5f, -1e-40f, -0.0f, 0.0f, 1e-45f, 0.25f, 0.5f, 7.0f, 3e38f,
        std::numeric_limits<float>::infinity()};
    for (float a : values)
        for (float b : values) {
            const std::uint32_t less = pide::detail::less_bit(pide::detail::order_key(pide::detail::bits_of(a)),
                                                              pide::detail::order_key(pide::detail::bits_of(b)));
            CHECK(less == static_cast<std::uint32_t>(a < b));
        }
    for (double x : {-kInf, -1.0, -0.3, -0.0, 0.1, 0.2, 0.21, 5.0, kInf}) {
        std::uint32_t clipped = 7;
        const double y = pide::clamp_select(x, -0.3, 0.2, 1u, clipped);
        CHECK(y == std::min(std::max(x, -0.3), 0.2));
        CHECK(clipped == static_cast<std::uint32_t>(x < -0.3 || x > 0.2));
        CHECK(pide::clamp_select(x, -0.3, 0.2, 0u, clipped) == x);
        CHECK(clipped == 0u);
    }
    std::uint32_t clipped = 7;
    CHECK(std::isnan(pide::clamp_select(std::numeric_limits<float>::quiet_NaN(), -0.3f, 0.2f, 1u, clipped)));
    CHECK(clipped == 0u);
    CHECK(pide::is_nan_bit(kInf) == 0u);
    CHECK(pide::is_nan_bit(-kNaN) == 1u);
}

TEST_CASE("a NaN command with saturation on is not reported as saturated") {
    // Sensor 0 carries +1e30 and the others -1e30: with samples near FLT_MAX the
    // products are +inf and -inf and the command is NaN.
    pide::RuntimeParameters p;
    p.period_s = 0.01;
    p.input_delay_s = 0.05;
    p.state_delay_s = 0.05;
    p.sensor_count = 9;
    p.j1.assign(9, -1e30);
    p.j1[0] = 1e30;
    p.g1.assign(6, 0.0);
    p.j0.assign(6, 0.0);
    p.saturation_enabled = true;
    p.saturation_lo = -0.3;
    p.saturation_hi = 0.2;
    p.safe_output = 0.125;
    pide::RuntimeController<float> controller(p);
    std::vector<float> huge(9, 3e38f);
    CHECK(controller.step(huge.data()) == 0.125f);
    const std::uint32_t flags = controller.last_status().flags;
    CHECK((flags & pide::kCommandNotFinite) != 0);
    CHECK((flags & pide::kSafeOutput) != 0);
    CHECK((flags & pide::kSaturated) == 0);
}
