// The exponential-sum fit of history coefficients (pide/gains/exponential_fit.hpp):
// - a known sum of exponentials (growing and decaying, real and complex
//   poles) is fitted to the tolerance on every tap, at no more than its order;
// - a kink (a jump of the first derivative) is found where it was put, and
//   each side is fitted;
// - noise cannot be fitted: its taps stay direct and the fallback is reported;
// - the midpoint law's outlet coefficients of paper case (i) at T = 1 ms are the
//   shifted kernel T G(1, .)/D2 to double rounding, and fit in few segments;
// - the paper's case (i) at T = 1 ms: the final outlet and input coefficient
//   arrays the controller builds (pide::RuntimeController) are fitted to the
//   tolerance, and the float recursion on the fitted tables follows the
//   double direct FIR of the true coefficients, within 1.5 (outlet ring) and
//   3 (input ring) times the direct float FIR's error, for a random walk and
//   a piecewise-constant input.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include "pide/exponential_history.hpp"
#include "pide/gains/config.hpp"
#include "pide/gains/exponential_fit.hpp"
#include "pide/gains/generate.hpp"
#include "pide/gains/history_sums.hpp"
#include "pide/history_ring.hpp"
#include "pide/runtime_controller.hpp"

namespace {

using pide::gains::ExponentialFit;
using pide::gains::ExponentialFitOptions;

// Every entry of c is either direct or in exactly one segment, and the segments meet the tolerance.
void check_cover(const ExponentialFit& fit, const std::vector<double>& c, double tolerance) {
    double scale = 0.0;
    for (double x : c) scale = std::max(scale, std::fabs(x));
    std::vector<int> covered(c.size(), 0);
    for (std::size_t l : fit.direct_lags) covered[l] += 1;
    for (const auto& s : fit.segments) {
        REQUIRE(s.first_lag + s.taps < c.size());  // the recursion reads entry lo + W
        for (std::size_t m = 0; m < s.taps; ++m) {
            covered[s.first_lag + m] += 1;
            const double f = static_cast<double>(pide::gains::fitted_coefficient(s, m));
            CHECK(std::fabs(f - c[s.first_lag + m]) <= tolerance * scale);
        }
    }
    for (std::size_t l = 0; l < c.size(); ++l) CHECK((covered[l] == 1 || (covered[l] == 0 && c[l] == 0.0)));
}

}  // namespace

TEST_CASE("exponential fit: a known sum of exponentials is recovered on every tap") {
    const std::size_t n = 1500;
    std::vector<double> c(n);
    for (std::size_t l = 0; l < n; ++l) {
        const double m = static_cast<double>(l);
        c[l] = 1e-3 * (std::exp(-m / 300.0) + 0.5 * std::exp(-m / 40.0) - 0.3) +
               2e-4 * std::exp(-m / 500.0) * std::cos(0.01 * m + 0.3) + 1e-9 * std::pow(1.01, m - 1000.0);
    }
    ExponentialFitOptions options;
    const ExponentialFit fit = pide::gains::fit_exponential_history(c, options);
    REQUIRE(fit.segments.size() == 1);
    CHECK(fit.fallbacks.empty());
    CHECK(fit.segments[0].order() <= 6);
    CHECK(fit.segments[0].max_error <= options.tolerance);
    CHECK(fit.direct_lags.size() <= 2);
    check_cover(fit, c, options.tolerance);
}

TEST_CASE("exponential fit: with double poles and residues, the same sum to 1e-11, at the order that fits") {
    // The screens that spare the long-double residue fit (a subsample's RMS, the fit in double)
    // must not rule out the lowest order that fits: five poles (a pair counts 2) fit, four
    // cannot (the smallest of the five terms is 1e4 times the tolerance).
    const std::size_t n = 1200;
    std::vector<double> c(n);
    for (std::size_t l = 0; l < n; ++l) {
        const double m = static_cast<double>(l);
        c[l] = std::exp(-m / 300.0) + 0.5 * std::exp(-m / 40.0) - 0.3 * std::exp(-m / 2000.0) +
               0.2 * std::exp(-m / 500.0) * std::cos(0.01 * m + 0.3);
    }
    ExponentialFitOptions options;
    options.tolerance = 1e-11;
    options.scalar_is_double = true;
    const ExponentialFit fit = pide::gains::fit_exponential_history(c, options);
    REQUIRE(fit.segments.size() == 1);
    CHECK(fit.fallbacks.empty());
    CHECK(fit.segments[0].order() == 5);
    CHECK(fit.segments[0].max_error <= options.tolerance);
    check_cover(fit, c, options.tolerance);
}

TEST_CASE("exponential fit: a kink is found where it is, and both sides are fitted") {
    const std::size_t n = 2000, kink = 700;
    std::vector<double> c(n);
    for (std::size_t l = 0; l < n; ++l) {
        const double m = static_cast<double>(l);
        c[l] = std::exp(-m / 400.0) + (l > kink ? 2e-3 * (m - kink) : 0.0);
    }
    ExponentialFitOptions options;
    const std::vector<std::size_t> kinks = pide::gains::find_kinks(c, options.tolerance);
    REQUIRE(!kinks.empty());
    for (std::size_t k : kinks) CHECK((k + 1 >= kink && k <= kink + 1));
    const ExponentialFit fit = pide::gains::fit_exponential_history(c, options);
    CHECK(fit.segments.size() == 2);
    CHECK(fit.fallbacks.empty());
    check_cover(fit, c, options.tolerance);
}

TEST_CASE("exponential fit: a kink spread over a few entries costs a few direct taps, not a split run") {
    // A kink at 1000 with an alternating footprint over +-5 entries (as the end weights of a
    // quadrature leave it): no entry stands out of its neighbourhood, so find_kinks does not
    // flag it, and the run is cut where the fit fails. Keeping the footprint at the end of each
    // half split the run into dozens of short pieces.
    std::vector<double> c(2000);
    for (std::size_t l = 0; l < c.size(); ++l) {
        const double m = static_cast<double>(l), d = m - 1000.0;
        const double footprint = std::fabs(d) < 6.0 ? 1e-3 * (1.0 - std::fabs(d) / 6.0) * (l % 2 ? 1.0 : -1.0) : 0.0;
        c[l] = std::exp(-m / 400.0) + (l > 1000 ? 2e-3 * d : 0.0) + footprint;
    }
    ExponentialFitOptions options;
    const ExponentialFit fit = pide::gains::fit_exponential_history(c, options);
    CHECK(fit.segments.size() == 2);
    CHECK(fit.direct_lags.size() <= 16);
    CHECK(fit.fallbacks.empty());
    check_cover(fit, c, options.tolerance);
}

TEST_CASE("exponential fit: a kink far below the tolerance is no kink") {
    // exp(-m/20000) with three spikes of 2e-11: they change the array a ten-thousandth of the
    // tolerance, but stand out of its very smooth second difference.
    std::vector<double> c(1000);
    for (std::size_t l = 0; l < c.size(); ++l) c[l] = std::exp(-static_cast<double>(l) / 20000.0);
    for (std::size_t l : {300u, 550u, 800u}) c[l] += 2e-11;
    ExponentialFitOptions options;
    CHECK(pide::gains::find_kinks(c, options.tolerance).empty());
    CHECK_FALSE(pide::gains::find_kinks(c, 1e-10).empty());  // a tolerance they do matter to
    const ExponentialFit fit = pide::gains::fit_exponential_history(c, options);
    CHECK(fit.segments.size() == 1);
    check_cover(fit, c, options.tolerance);
}

TEST_CASE("exponential fit: noise stays direct and is reported") {
    std::mt19937_64 rng(7);
    std::vector<double> c(400);
    for (double& x : c) x = static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5;
    ExponentialFitOptions options;
    options.max_order = 6;
    const ExponentialFit fit = pide::gains::fit_exponential_history(c, options);
    CHECK(fit.segments.empty());
    CHECK(fit.direct_lags.size() == c.size());
    CHECK(!fit.fallbacks.empty());
    check_cover(fit, c, options.tolerance);
}

TEST_CASE("exponential fit: the midpoint law's outlet coefficients are the smooth shifted kernel, in few segments") {
    // Paper case (i) at T = 1 ms with the law at the middle of the hold (the default): away from
    // the reconstruction's window at the newest lags, the outlet weight of lag l is
    // T G(1, 1 - (l + 1/2) T / D2) / D2 (pide/gains/hold_midpoint.hpp), evaluated here from the
    // kernel solution itself. The array the fit gets must be that to double rounding (a float's
    // rounding noise of the stored tables would cut it into many short segments).
    const pide::gains::Config config = pide::gains::load_config(PIDE_GAINS_PAPER_CONFIG_DIR "/paper_case_i.conf");
    const pide::gains::Generated generated = pide::gains::generate(config, false);
    REQUIRE(pide::gains::law_shape(generated).jump_slots > 0);
    const pide::gains::HistoryCoefficients c = pide::gains::history_coefficients(generated);
    double scale = 0.0;
    for (double x : c.outlet) scale = std::max(scale, std::fabs(x));
    const double period = config.period_s, d2 = config.state_delay_s;
    const auto last = static_cast<std::size_t>(std::lround(d2 / period));  // lag D2/T weighs the source term
    const std::size_t window = config.reconstruction_factor();             // lags the reconstruction corrects
    double worst = 0.0;
    for (std::size_t lag = window; lag < last; ++lag) {
        const double y = 1.0 - (static_cast<double>(lag) + 0.5) * period / d2;
        const double shifted = period * generated.solve.solution.g1(y) / d2;
        worst = std::max(worst, std::fabs(c.outlet[lag] - shifted) / scale);
    }
    CHECK(worst <= 1e-12);
    ExponentialFitOptions options;
    const ExponentialFit outlet = pide::gains::fit_exponential_history(c.outlet, options);
    const ExponentialFit input = pide::gains::fit_exponential_history(c.input, options);
    std::size_t poles = 0;
    for (const ExponentialFit* fit : {&outlet, &input})
        for (const auto& s : fit->segments) poles += s.order();
    MESSAGE("outlet: " << outlet.segments.size() << " segments, input: " << input.segments.size() << " segments, "
                       << poles << " poles, " << outlet.direct_lags.size() + input.direct_lags.size()
                       << " direct taps");
    // The outlet kernel G(1, .) has one kink inside (y = D1/D2, lag 1000): two segments, and the
    // study's size for the plain law's coefficients (about 24 poles in all).
    CHECK(outlet.segments.size() <= 3);
    CHECK(input.segments.size() <= 2);
    CHECK(poles <= 24);
    CHECK(outlet.direct_lags.size() + input.direct_lags.size() <= 60);
    check_cover(outlet, c.outlet, options.tolerance);
    check_cover(input, c.input, options.tolerance);
}

TEST_CASE("exponential fit: paper case (i), the controller's own coefficients, and the float recursion on them") {
    pide::gains::Config config = pide::gains::load_config(PIDE_GAINS_PAPER_CONFIG_DIR "/paper_case_i.conf");
    config.history_sums = pide::gains::HistorySumsSetting::exponential;
    const pide::gains::Generated generated = pide::gains::generate(config, false);
    // The controller of the header: its tables as stored (float).
    pide::RuntimeParameters p;
    static_cast<pide::GainsSettings&>(p) = pide::gains::gains_settings(generated);
    p.j1 = pide::gains::as_stored(config, generated.tables.j1);
    p.g1 = pide::gains::as_stored(config, generated.tables.g1);
    p.j0 = pide::gains::as_stored(config, generated.tables.j0);
    p.spatial_correction = pide::gains::as_stored(config, generated.correction.spatial);
    p.outlet_correction = pide::gains::as_stored(config, generated.correction.outlet);
    p.jump_correction = pide::gains::as_stored(config, generated.correction.jump);
    p.outlet_history_sums = generated.history.outlet;
    p.input_history_sums = generated.history.input;
    const pide::RuntimeController<double> controller(p);
    const pide::LawTables<double>& t = controller.law_tables();
    const std::vector<double> outlet(t.outlet_coefficients, t.outlet_coefficients + t.outlet_tap_count);
    const std::vector<double> input(t.input_coefficients, t.input_coefficients + t.input_tap_count);
    ExponentialFitOptions options;
    for (const std::vector<double>* c : {&outlet, &input}) {
        const std::string name = c == &outlet ? "outlet" : "input";
        const ExponentialFit& fit = c == &outlet ? generated.history.outlet_fit : generated.history.input_fit;
        std::size_t order = 0;
        for (const auto& s : fit.segments) order += s.order();
        MESSAGE(name << ": " << c->size() << " taps, " << fit.segments.size() << " segments, " << order << " poles, "
                     << fit.direct_lags.size() << " direct taps, " << fit.fallbacks.size() << " fallbacks, max error "
                     << fit.max_error);
        // The controller's coefficients carry the float rounding of the stored correction as
        // well (at most 2^-24 of max |c|) besides the fit's tolerance.
        check_cover(fit, *c, options.tolerance + 0x1.0p-24);
        CHECK(fit.direct_lags.size() * 10 <= c->size());  // at most a tenth of the taps stay direct

        // The float recursion on the fitted tables against the double FIR of the true
        // coefficients, and the direct float FIR, over 2e5 steps of a random walk and of a
        // piecewise-constant input (a new level in [-1, 1] every 1733 steps).
        for (const bool steps : {false, true}) {
            CAPTURE(steps);
            const pide::gains::ExponentialHistoryTables<float> tables(fit, *c);
            std::vector<float> state(tables.state_words());
            std::vector<std::uint32_t> phases(pide::kSegmentPhaseWords * tables.segments.size());
            const pide::ExponentialBuffers<float> buffers{state.data(), phases.data()};
            pide::exponential_reset(tables.view(), buffers);
            const std::size_t n = c->size();
            std::vector<float> ring(pide::ring_storage_words(n), 0.0f), fir(pide::ring_coefficient_words(n), 0.0f);
            for (std::size_t i = 0; i < n; ++i) fir[i] = static_cast<float>((*c)[i]);
            std::size_t head = 0;
            std::mt19937_64 rng(steps ? 4 : 3);
            auto uniform = [&rng]() { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
            double x = 0.0, worst_exponential = 0.0, worst_fir = 0.0, scale = 0.0;
            for (std::size_t k = 0; k < 200000; ++k) {
                if (!steps)
                    x = 0.9995 * x + 0.02 * uniform();
                else if (k % 1733 == 0)
                    x = 2.0 * uniform();
                head = pide::ring_previous_slot(head, n);
                ring[head] = static_cast<float>(x);
                pide::ring_refresh_mirror(ring.data(), n);
                const float h = pide::exponential_step(tables.view(), buffers, ring.data(), n, head);
                if (k % 11 != 0) continue;
                long double exact = 0;
                for (std::size_t i = 0; i < n; ++i) exact += static_cast<long double>((*c)[i]) * ring[(head + i) % n];
                pide::DotLanes<float> lanes;
                pide::ring_accumulate(lanes, fir.data(), ring.data(), n, head);
                const double r = static_cast<double>(exact);
                worst_exponential = std::max(worst_exponential, std::fabs(static_cast<double>(h) - r));
                worst_fir = std::max(worst_fir, std::fabs(static_cast<double>(pide::lanes_total(lanes)) - r));
                scale = std::max(scale, std::fabs(r));
            }
            MESSAGE(name << std::string(steps ? " steps" : " walk") << ", float error / max |H|: exponential "
                         << worst_exponential / scale << ", direct FIR " << worst_fir / scale);
            CHECK(worst_exponential <= 2e-6 * scale);
            // Both rings within 1.5 times the direct float FIR's error (docs/results.md section 10).
            CHECK(worst_exponential <= 1.5 * worst_fir);
        }
    }
}
