// pide/compiled_history_sums.hpp - a header's encoded history sums
// (history_sums = exponential) decoded at compile time into the flash tables
// of pide/exponential_history.hpp, for pide::Controller and
// pide::OutletController (C++17, constexpr).
//
//     CompiledHistorySums<Scalar, counts>   segments, real modes, complex pairs, and the direct taps
//                                           in blocks of 8 lags (coefficients from the full table)
//     HistorySumState<Scalar, counts>       the recursion's RAM: counts.state_words, and kSegmentPhaseWords per segment
//
// Direct history sums give counts of zero: empty arrays, never read.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "pide/exponential_history.hpp"

namespace pide {

/// Array extents for the counts (at least 1, so that empty tables still have a valid data()).
constexpr std::size_t history_extent(std::size_t n) { return n == 0 ? 1 : n; }

template <class Scalar, std::size_t kSegments, std::size_t kReal, std::size_t kPairs, std::size_t kDirectBlocks>
struct CompiledHistorySums {
    std::array<ExponentialSegment, history_extent(kSegments)> segments{};
    std::array<RealMode<Scalar>, history_extent(kReal)> real{};
    std::array<PairMode<Scalar>, history_extent(kPairs)> pairs{};
    std::array<std::uint32_t, history_extent(kDirectBlocks)> block_lags{};
    std::array<Scalar, history_extent((kDirectBlockLags * kDirectBlocks))> block_coefficients{};
};

/// Decodes words (a valid encoding with these counts) against the full coefficient table.
template <class Scalar, std::size_t kSegments, std::size_t kReal, std::size_t kPairs, std::size_t kDirectBlocks,
          class Words>
constexpr CompiledHistorySums<Scalar, kSegments, kReal, kPairs, kDirectBlocks> compile_history_sums(
    const Words& words, const EncodedHistoryCounts& counts, const Scalar* coefficients) {
    CompiledHistorySums<Scalar, kSegments, kReal, kPairs, kDirectBlocks> out{};
    if (counts.valid)
        decode_history(words.data(), counts, coefficients, out.segments.data(), out.real.data(), out.pairs.data(),
                       out.block_lags.data(), out.block_coefficients.data());
    return out;
}

/// The view of compiled tables that the step reads.
template <class Compiled>
constexpr auto history_sum_tables(const Compiled& c, const EncodedHistoryCounts& counts) {
    using Scalar = typename decltype(c.block_coefficients)::value_type;
    return ExponentialTables<Scalar>{c.segments.data(),   counts.segments,     c.real.data(),
                                     c.pairs.data(),      c.block_lags.data(), c.block_coefficients.data(),
                                     counts.direct_blocks};
}

template <class Scalar, std::size_t kStateWords, std::size_t kSegments>
struct HistorySumState {
    std::array<Scalar, history_extent(kStateWords)> modes{};
    std::array<std::uint32_t, history_extent(kSegmentPhaseWords* kSegments)> phases{};
    ExponentialBuffers<Scalar> buffers() noexcept { return {modes.data(), phases.data()}; }
};

}  // namespace pide
