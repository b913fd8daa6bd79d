// history_sums = auto (pide/gains/history_cost.hpp): a fitted segment stays
// exponential only where the model counts fewer instructions per step than
// its taps as a dot product; the other segments become direct taps with the
// reason reported, and a generation with no segment kept writes direct sums.
// Checked on a hand-made fit against the model's formula, and on paper case
// (i) at T = 1 ms (long windows: exponential) and T = 10 ms (a few hundred
// taps per window: direct), where history_sums = exponential keeps the fits.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "pide/gains/config.hpp"
#include "pide/gains/generate.hpp"
#include "pide/gains/history_cost.hpp"

namespace {

using pide::gains::ExponentialFit;
using pide::gains::FittedSegment;

FittedSegment segment(std::size_t first_lag, std::size_t taps, std::size_t real_poles, std::size_t pairs) {
    FittedSegment s;
    s.first_lag = first_lag;
    s.taps = taps;
    s.block = 50;
    for (std::size_t i = 0; i < real_poles; ++i) s.poles.push_back({{0.99, 0.0}, {1.0, 0.0}, true});
    for (std::size_t i = 0; i < pairs; ++i) s.poles.push_back({{0.99, 0.01}, {1.0, 0.5}, false});
    return s;
}

bool reason_names_cost(const std::string& reason) {
    return reason.find("cheaper as a dot product") != std::string::npos &&
           reason.find("instructions") != std::string::npos;
}

pide::gains::Generated paper_case_i(double period_s, pide::gains::HistorySumsSetting setting) {
    pide::gains::Config config = pide::gains::load_config(PIDE_GAINS_PAPER_CONFIG_DIR "/paper_case_i.conf");
    config.period_s = period_s;
    config.history_sums = setting;
    return pide::gains::generate(config, false);
}

}  // namespace

TEST_CASE("history cost: a segment stays exponential only where its model count is below its dot product's") {
    // 3 real poles and a pair: 119 + 3 * 51 + 104 = 376 instructions, the break-even at 376 / 1.5 = 250.7 taps.
    CHECK(pide::gains::exponential_instructions(segment(0, 10, 3, 1)) == doctest::Approx(376.0));
    CHECK(pide::gains::direct_instructions(251) == doctest::Approx(376.5));
    ExponentialFit fit;
    fit.direct_lags = {0, 251, 502};
    // A run the fit left direct before (lags 1503..1566), after the segments.
    for (std::size_t l = 1503; l < 1567; ++l) fit.direct_lags.push_back(l);
    fit.fallbacks = {{1503, 64, "no fit up to the largest order"}};
    // Lags 1..250 and 252..501 (250 taps each: 375.0 instructions as a dot product), then 503..1502.
    fit.segments = {segment(1, 250, 3, 1), segment(252, 250, 3, 1), segment(503, 1000, 3, 1)};
    fit.segments[1].max_error = 5e-8;
    fit.segments[2].max_error = 2e-8;
    fit.max_error = 5e-8;
    pide::gains::keep_cheaper_segments(fit);
    REQUIRE(fit.segments.size() == 1);
    CHECK(fit.segments[0].first_lag == 503);
    CHECK(fit.max_error == 2e-8);  // over the kept segment only
    // Lags 0..502 are now all direct, then the earlier run, in increasing order, each once.
    REQUIRE(fit.direct_lags.size() == 503 + 64);
    for (std::size_t l = 0; l < 503; ++l) CHECK(fit.direct_lags[l] == l);
    for (std::size_t l = 0; l < 64; ++l) CHECK(fit.direct_lags[503 + l] == 1503 + l);
    REQUIRE(fit.fallbacks.size() == 3);
    CHECK(fit.fallbacks[0].first_lag == 1);
    CHECK(fit.fallbacks[1].first_lag == 252);
    CHECK(fit.fallbacks[2].first_lag == 1503);
    CHECK_FALSE(reason_names_cost(fit.fallbacks[2].reason));
    for (std::size_t i = 0; i < 2; ++i) {
        const auto& f = fit.fallbacks[i];
        CAPTURE(f.reason);
        CHECK(f.taps == 250);
        CHECK(f.reason ==
              "cheaper as a dot product: 375.0 instructions per step on the Cortex-M4F against 376.0 for its 5 "
              "poles (history_sums = auto)");
    }
}

TEST_CASE("history cost: auto gives paper case (i) exponential sums at T = 1 ms and dot products at T = 10 ms") {
    using pide::gains::HistorySumsSetting;
    const pide::gains::Generated fine = paper_case_i(0.001, HistorySumsSetting::automatic);
    CHECK(pide::gains::gains_settings(fine).history_sums == pide::HistorySums::exponential);
    CHECK_FALSE(fine.history.outlet.empty());
    for (const ExponentialFit* fit : {&fine.history.outlet_fit, &fine.history.input_fit}) {
        CHECK_FALSE(fit->segments.empty());
        for (const FittedSegment& s : fit->segments)
            CHECK(pide::gains::exponential_instructions(s) < pide::gains::direct_instructions(s.taps));
    }

    const pide::gains::Generated coarse = paper_case_i(0.01, HistorySumsSetting::automatic);
    CHECK(pide::gains::gains_settings(coarse).history_sums == pide::HistorySums::direct);
    CHECK(coarse.history.fitted);
    CHECK(coarse.history.outlet.empty());
    CHECK(coarse.history.input.empty());
    for (const ExponentialFit* fit : {&coarse.history.outlet_fit, &coarse.history.input_fit}) {
        CHECK(fit->segments.empty());
        // At least one segment of each ring was fitted and then judged dearer.
        CHECK(std::any_of(fit->fallbacks.begin(), fit->fallbacks.end(),
                          [](const auto& f) { return reason_names_cost(f.reason); }));
    }

    const pide::gains::Generated forced = paper_case_i(0.01, HistorySumsSetting::exponential);
    CHECK(pide::gains::gains_settings(forced).history_sums == pide::HistorySums::exponential);
    for (const ExponentialFit* fit : {&forced.history.outlet_fit, &forced.history.input_fit}) {
        CHECK_FALSE(fit->segments.empty());
        CHECK(std::none_of(fit->fallbacks.begin(), fit->fallbacks.end(),
                           [](const auto& f) { return reason_names_cost(f.reason); }));
    }
}
