#include "pide/gains/history_cost.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

namespace pide::gains {

namespace {

std::string one_decimal(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", x);
    return text;
}

}  // namespace

double exponential_instructions(const FittedSegment& segment) {
    double instructions = kSegmentInstructions;
    for (const FittedPole& p : segment.poles) instructions += p.real ? kRealPoleInstructions : kPairInstructions;
    return instructions;
}

double direct_instructions(std::size_t taps) { return kDirectInstructionsPerTap * static_cast<double>(taps); }

void keep_cheaper_segments(ExponentialFit& fit) {
    std::vector<FittedSegment> kept;
    double max_error = 0.0;
    for (FittedSegment& s : fit.segments) {
        const double exponential = exponential_instructions(s), direct = direct_instructions(s.taps);
        if (exponential < direct) {
            max_error = std::max(max_error, s.max_error);
            kept.push_back(std::move(s));
            continue;
        }
        for (std::size_t l = s.first_lag; l < s.first_lag + s.taps; ++l) fit.direct_lags.push_back(l);
        fit.fallbacks.push_back({s.first_lag, s.taps,
                                 "cheaper as a dot product: " + one_decimal(direct) +
                                     " instructions per step on the Cortex-M4F against " + one_decimal(exponential) +
                                     " for its " + std::to_string(s.order()) + " poles (history_sums = auto)"});
    }
    fit.segments = std::move(kept);
    fit.max_error = max_error;
    std::sort(fit.direct_lags.begin(), fit.direct_lags.end());
    std::sort(fit.fallbacks.begin(), fit.fallbacks.end(),
              [](const DirectRun& a, const DirectRun& b) { return a.first_lag < b.first_lag; });
}

}  // namespace pide::gains
