// pide/gains/history_cost.hpp - instructions per step of a history segment on
// the Cortex-M4F, the model by which history_sums = auto keeps a fitted
// segment or sums its taps as a dot product:
//
//     exponential:  kSegmentInstructions + kRealPoleInstructions r + kPairInstructions p
//     direct:       kDirectInstructionsPerTap W
//
// for a segment of W taps with r real poles and p complex pairs. The
// constants are the assembly kernels' counts (bench_instructions of the
// cortex-m4f build, docs/results.md section 10): a real pole 51 instructions,
// a pair 104, a segment's schedule, samples and loop set-up 119, the dot
// product 12 instructions per block of 8 taps plus the ring's runs. A
// segment stays exponential only where its count is the smaller one: at
// coarse sampling (windows of a few hundred taps) the dot product wins. The
// constants are the float kernels' on the Cortex-M4F, used as the model for
// every target and scalar (a port to another core may want its own counts),
// and leave out the few instructions per ring that the recursion's blocks of
// direct taps add over a dot product.
#pragma once

#include <cstddef>

#include "pide/gains/exponential_fit.hpp"

namespace pide::gains {

inline constexpr double kSegmentInstructions = 119.0;
inline constexpr double kRealPoleInstructions = 51.0;
inline constexpr double kPairInstructions = 104.0;
inline constexpr double kDirectInstructionsPerTap = 1.5;

/// The model's instructions per step of a fitted segment.
double exponential_instructions(const FittedSegment& segment);
/// The model's instructions per step of taps summed as a dot product.
double direct_instructions(std::size_t taps);

/// The segments of fit that take no fewer instructions than their taps as a dot product
/// become direct taps (fit.direct_lags, increasing), each reported in fit.fallbacks with both
/// counts; fit.max_error is then over the segments kept.
void keep_cheaper_segments(ExponentialFit& fit);

}  // namespace pide::gains
