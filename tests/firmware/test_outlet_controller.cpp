// pide::OutletController (outlet feedback) against the law written out
// directly from the header's k_y, k_u and outlet_jump_lag N_o in long double:
//
//     z_k = y_k - (U_{k-N_o} - U_{k-N_o-1})/2
//     U_k (1 - k_u[0]) = sum_{l<L_y} k_y[l] z_{k-l} + sum_{1<=l<L_u} k_u[l] U_{k-l}
//
// with y and U zero before the first step (reset) or the preloaded past, and
// U the value the controller applied (after filter, clamp and safe state).
// Also: bad outlet samples, saturation, the output filter, preload, the
// run-time controller of the same kind, and no heap.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "pide/outlet_controller.hpp"
#include "pide/runtime_controller.hpp"

namespace {

using Real = long double;

constexpr double filter_weight(std::size_t l, double scale, double rate) {
    // A decaying oscillation, not a polynomial: every lag has its own value.
    double x = 1.0;
    for (std::size_t i = 0; i < l; ++i) x *= rate;
    const double phase = static_cast<double>(l % 7) - 3.0;
    return scale * x * (1.0 + 0.1 * phase);
}

template <std::size_t N>
constexpr std::array<double, N> filter_table(double scale, double rate, double first) {
    std::array<double, N> t{};
    for (std::size_t l = 0; l < N; ++l) t[l] = filter_weight(l, scale, rate);
    t[0] = first;
    return t;
}

/// A header as gains_gen writes it for `feedback = outlet`, written out by
/// hand (named members) with chosen filter lengths and jump lag N_o: T = 1/(N_o-1) and
/// D1 = T, so that N_o T = 1 + D1 (the contract's rule), D2 = 2 T.
template <std::size_t Ly, std::size_t Lu, bool Saturate = false, int FilterTauPeriods = 0, bool Plausible = false,
          std::size_t M = 3>
struct OutletGains {
    using Scalar = double;
    static constexpr std::uint32_t format_version = pide::kGainsFormatVersion;
    static constexpr std::uint64_t config_digest = 0x1ULL;
    static constexpr double period_s = 1.0 / static_cast<double>(M - 1);
    static constexpr double input_delay_s = period_s;
    static constexpr double state_delay_s = 2.0 * period_s;
    static constexpr std::size_t sensor_count = 1;
    static constexpr pide::Quadrature quadrature = pide::Quadrature::trapezoid;
    static constexpr double output_filter_tau_s = FilterTauPeriods * period_s;
    static constexpr bool saturation_enabled = Saturate;
    static constexpr double saturation_lo = Saturate ? -0.5 : 0.0;
    static constexpr double saturation_hi = Saturate ? 0.4 : 0.0;
    static constexpr bool sensor_range_enabled = Plausible;
    static constexpr double sensor_range_lo = Plausible ? -2.0 : 0.0;
    static constexpr double sensor_range_hi = Plausible ? 2.0 : 0.0;
    static constexpr bool command_limit_enabled = Plausible;
    static constexpr double command_limit = Plausible ? 1.5 : 0.0;
    static constexpr std::size_t reconstruction_factor = 1;
    static constexpr std::size_t spatial_node_count = 0;
    static constexpr std::size_t outlet_lag_count = 0;
    static constexpr std::size_t input_lag_count = 0;
    static constexpr bool source_correction = false;
    static constexpr bool hold_midpoint = false;
    static constexpr std::size_t spatial_correction_count = 0;
    static constexpr std::size_t outlet_correction_count = 0;
    static constexpr std::size_t jump_correction_count = 0;
    static constexpr pide::Feedback feedback = pide::Feedback::outlet;
    static constexpr std::size_t outlet_filter_count = Ly;
    static constexpr std::size_t input_filter_count = Lu;
    static constexpr std::size_t outlet_jump_lag = M;
    static constexpr pide::HistorySums history_sums = pide::HistorySums::direct;
    static constexpr std::size_t outlet_history_words = 0;
    static constexpr std::size_t input_history_words = 0;
    static constexpr std::array<double, 0> j1{}, g1{}, j0{}, spatial_correction{}, outlet_correction{},
        outlet_history_sums{}, input_history_sums{}, jump_correction{};
    static constexpr std::array<double, Ly> k_y = filter_table<Ly>(-0.9, 0.97, -1.3);
    static constexpr std::array<double, Lu> k_u = filter_table<Lu>(0.05, 0.95, 0.21);
};

/// The law from the header's tables; y and applied U are the records of all steps.
template <class Gains>
Real law_command(const std::vector<double>& y, const std::vector<double>& applied, std::size_t k,
                 const std::vector<double>& y_past = {}, const std::vector<double>& u_past = {}) {
    auto y_at = [&](std::size_t l) -> Real {  // y_{k-l}
        if (l <= k) return y[k - l];
        const std::size_t back = l - k;  // lag before the first step
        return back < y_past.size() ? y_past[back] : 0.0;
    };
    auto u_at = [&](std::size_t l) -> Real {
        if (l <= k) return applied[k - l];
        const std::size_t back = l - k;
        return back < u_past.size() ? u_past[back] : 0.0;
    };
    auto z_at = [&](std::size_t l) -> Real {
        const std::size_t m = Gains::outlet_jump_lag;
        return y_at(l) - (u_at(l + m) - u_at(l + m + 1)) / 2;
    };
    Real sum = 0;
    for (std::size_t l = 0; l < Gains::outlet_filter_count; ++l) sum += static_cast<Real>(Gains::k_y[l]) * z_at(l);
    for (std::size_t l = 1; l < Gains::input_filter_count; ++l) sum += static_cast<Real>(Gains::k_u[l]) * u_at(l);
    return sum / (1 - static_cast<Real>(Gains::k_u[0]));
}

double outlet_sample(std::size_t k) {
    return std::sin(0.37 * static_cast<double>(k)) + 0.3 * std::cos(0.011 * static_cast<double>(k * k));
}

template <class Gains>
void check_against_law(std::size_t steps) {
    pide::OutletController<Gains> controller;
    std::vector<double> y, applied;
    for (std::size_t k = 0; k < steps; ++k) {
        y.push_back(outlet_sample(k));
        applied.push_back(controller.step(y.back()));
        const Real expected = law_command<Gains>(y, applied, k);
        CHECK(applied.back() == doctest::Approx(static_cast<double>(expected)).epsilon(1e-12).scale(1.0));
    }
    CHECK(controller.last_status().flags == pide::kStatusOk);
}

}  // namespace

TEST_CASE("outlet controller: the step is the two-filter law, over filter lengths around the 8-tap blocks") {
    check_against_law<OutletGains<1, 5>>(60);  // lag N_o + 1 = 4 is the input ring's last slot
    check_against_law<OutletGains<7, 9>>(80);
    check_against_law<OutletGains<8, 8>>(80);
    check_against_law<OutletGains<17, 5>>(80);
    check_against_law<OutletGains<17, 12, false, 0, false, 10>>(120);
    check_against_law<OutletGains<301, 131, false, 0, false, 129>>(
        900);  // several ring wraps; lag N_o + 1 the last slot
    check_against_law<OutletGains<301, 131, false, 0, false, 40>>(900);
    using G = OutletGains<301, 131, false, 0, false, 129>;
    using C = pide::OutletController<G>;
    CHECK(C::kOutletTapCount == 301);
    CHECK(C::kInputTapCount == 130);
    CHECK(C::kTapCount == 431);
    CHECK(C::kMultiplyAddCount == 304 + 136);
}

TEST_CASE("outlet controller: a bad outlet sample holds the last good one, flags it, never enters the history") {
    using G = OutletGains<23, 15>;
    pide::OutletController<G> controller;
    pide::FaultPolicy<double> policy;
    policy.max_bad_outlet_steps = 3;
    policy.safe_output = 0.125;
    controller.set_fault_policy(policy);
    std::vector<double> seen, applied;  // seen: the y the law uses
    for (std::size_t k = 0; k < 120; ++k) {
        double y = outlet_sample(k);
        const bool bad = (k >= 20 && k < 22) || (k >= 50 && k < 56) || k == 90;
        if (bad) y = k % 2 == 0 ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
        seen.push_back(bad ? (seen.empty() ? 0.0 : seen.back()) : y);
        const double u = controller.step(y);
        const pide::StepStatus& st = controller.last_status();
        CHECK(std::isfinite(u));
        CHECK(((st.flags & pide::kOutletSampleBad) != 0) == bad);
        const bool safe = k >= 52 && k < 56;  // the third bad sample in a row and on
        CHECK(((st.flags & pide::kSafeOutput) != 0) == safe);
        applied.push_back(u);
        if (safe)
            CHECK(u == 0.125);
        else
            CHECK(u == doctest::Approx(static_cast<double>(law_command<G>(seen, applied, k))).epsilon(1e-12));
    }
    CHECK(controller.last_status().total_bad_samples == 9);
    CHECK(controller.last_status().total_safe_steps == 4);
}

TEST_CASE("outlet controller: a sample outside sensor_range is a fault like NaN, a large command is flagged") {
    using G = OutletGains<23, 15, false, 0, true>;  // sensor_range [-2, 2], command_limit 1.5
    pide::OutletController<G> controller;
    std::vector<double> seen, applied;
    std::size_t flagged_commands = 0;
    for (std::size_t k = 0; k < 100; ++k) {
        double y = 1.9 * outlet_sample(k) / 1.3;
        const bool implausible = k == 30 || k == 31 || k == 70;
        if (implausible) y = k == 70 ? -1e30 : 2.0001;
        seen.push_back(implausible ? seen.back() : y);
        const double u = controller.step(y);
        applied.push_back(u);
        const pide::StepStatus& st = controller.last_status();
        CHECK(((st.flags & pide::kOutletSampleBad) != 0) == implausible);
        CHECK(u == doctest::Approx(static_cast<double>(law_command<G>(seen, applied, k))).epsilon(1e-12));
        const bool large = std::fabs(u) > 1.5;  // no filter, no clamp: the command is applied
        CHECK(((st.flags & pide::kCommandOutOfRange) != 0) == large);
        flagged_commands += large ? 1 : 0;
    }
    CHECK(flagged_commands > 0);
    CHECK(controller.last_status().total_bad_samples == 3);
}

TEST_CASE("outlet controller: saturation and the output filter act on the applied input the history holds") {
    using G = OutletGains<19, 11, true, 3>;  // tau = 3 T: a = 0.25
    pide::OutletController<G> controller;
    std::vector<double> y, applied;
    double previous = 0.0;
    std::size_t clipped = 0;
    for (std::size_t k = 0; k < 200; ++k) {
        y.push_back(3.0 * outlet_sample(k));
        const double u = controller.step(y.back());
        applied.push_back(u);
        const double command = static_cast<double>(law_command<G>(y, applied, k));  // reads lags >= 1 of U only
        const double filtered = 0.75 * previous + 0.25 * command;
        const double expected = std::fmin(0.4, std::fmax(-0.5, filtered));
        CHECK(u == doctest::Approx(expected).epsilon(1e-12));
        const bool clip = filtered < -0.5 || filtered > 0.4;
        clipped += clip ? 1 : 0;
        CHECK(((controller.last_status().flags & pide::kSaturated) != 0) == clip);
        previous = u;
    }
    CHECK(clipped > 10);  // the test exercises the clamp
    CHECK(clipped < 190);
}

TEST_CASE("outlet controller: preload gives the law with the known past, unknown lags as zero") {
    using G = OutletGains<40, 25, false, 0, false, 6>;
    pide::OutletController<G> controller;
    std::vector<double> y_past(40, 0.0), u_past(25, 0.0);  // [lag] before the first step
    for (std::size_t l = 1; l < 30; ++l) y_past[l] = std::cos(0.2 * static_cast<double>(l));  // known to lag 29
    for (std::size_t l = 1; l < 12; ++l) u_past[l] = 0.01 * static_cast<double>(l);           // known to lag 11
    std::size_t deepest_input_lag = 0;  // the ring's 24 lags, and l + N_o + 1 for the outlet ring's z
    controller.preload(
        [&](std::size_t l) {
            deepest_input_lag = std::max(deepest_input_lag, l);
            return l < 12 ? u_past[l] : 0.0;
        },
        [&](std::size_t l) { return l < 30 ? y_past[l] : 0.0; });
    CHECK(controller.last_applied() == u_past[1]);
    CHECK(deepest_input_lag == 39 + G::outlet_jump_lag + 1);
    std::vector<double> y, applied;
    for (std::size_t k = 0; k < 100; ++k) {
        y.push_back(outlet_sample(k));
        applied.push_back(controller.step(y.back()));
        CHECK(applied.back() ==
              doctest::Approx(static_cast<double>(law_command<G>(y, applied, k, y_past, u_past))).epsilon(1e-12));
    }
    controller.reset();
    CHECK(controller.step(1.0) == doctest::Approx(G::k_y[0] / (1.0 - G::k_u[0])).epsilon(1e-15));
}

TEST_CASE("outlet controller: the run-time controller of the outlet kind gives the same outputs") {
    using G = OutletGains<57, 33>;
    pide::RuntimeParameters p;
    p.input_delay_s = G::input_delay_s;
    p.state_delay_s = G::state_delay_s;
    p.period_s = G::period_s;
    p.sensor_count = 1;
    p.quadrature = G::quadrature;
    p.feedback = pide::Feedback::outlet;
    p.outlet_filter_count = G::outlet_filter_count;
    p.input_filter_count = G::input_filter_count;
    p.outlet_jump_lag = G::outlet_jump_lag;
    p.k_y.assign(G::k_y.begin(), G::k_y.end());
    p.k_u.assign(G::k_u.begin(), G::k_u.end());
    pide::RuntimeController<double> runtime(p);
    pide::OutletController<G> fixed;
    for (std::size_t k = 0; k < 300; ++k) {
        double y = outlet_sample(k);
        CHECK(runtime.step(&y) == fixed.step(y));
    }
    // The jump lag must be (1 + D1)/T and leave lag N_o + 1 in the input ring.
    for (std::size_t lag : {std::size_t{0}, std::size_t{4}, G::input_filter_count - 1}) {
        pide::RuntimeParameters q = p;
        q.outlet_jump_lag = lag;
        if (lag == G::input_filter_count - 1) {
            q.period_s =
                (1.0 + q.input_delay_s) / static_cast<double>(lag);  // N_o T = 1 + D1, but lag N_o + 1 is past the ring
        }
        CHECK_THROWS_WITH_AS(pide::RuntimeController<double>{q}, doctest::Contains("outlet_jump_lag"),
                             std::invalid_argument);
    }
    p.k_u[0] = 1.0;
    CHECK_THROWS_WITH_AS(pide::RuntimeController<double>{p}, doctest::Contains("1 - c_0 == 0"), std::invalid_argument);
    p.k_u[0] = 0.2;
    p.input_filter_count = 1;
    p.k_u.resize(1);
    CHECK_THROWS_WITH_AS(pide::RuntimeController<double>{p}, doctest::Contains("input_filter_count >= 2"),
                         std::invalid_argument);
}

TEST_CASE("outlet controller: a jump correction that would overflow stores the sample itself, and stays finite") {
    using G = OutletGains<4, 6>;  // M = 3: z_k = y_k - (U_{k-3} - U_{k-4})/2
    pide::OutletController<G, float> controller;
    const double big = 0.5 * static_cast<double>(std::numeric_limits<float>::max());
    const double jump = 1.2 * big;  // U_{-3} - U_{-4} = 2 jump: y_0 - jump overflows float
    controller.preload([&](std::size_t l) { return static_cast<float>(l == 3 ? jump : (l == 4 ? -jump : 0.0)); },
                       [](std::size_t) { return 0.0f; });
    const float u = controller.step(static_cast<float>(-big));
    CHECK(std::isfinite(u));
    CHECK(controller.last_status().flags == pide::kStatusOk);
    // The stored outlet value is y_0 itself; the preloaded z_{-1} = 0 - (U_{-4} - U_{-5})/2 = jump/2.
    const double stored_jump = static_cast<double>(static_cast<float>(jump));
    const double expected =
        (G::k_y[0] * -big + G::k_y[1] * 0.5 * stored_jump + G::k_u[3] * stored_jump - G::k_u[4] * stored_jump) /
        (1.0 - G::k_u[0]);
    CHECK(static_cast<double>(u) == doctest::Approx(expected).epsilon(1e-5));
}
