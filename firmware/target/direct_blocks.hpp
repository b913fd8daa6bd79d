// Blocks of direct taps (pide::ExponentialTables) from constant lists of
// increasing lags and their coefficients, and the tables' view of constant
// arrays, at compile time, for the target programs that build exponential
// tables by hand.
#pragma once

#include <cstddef>
#include <cstdint>

#include "pide/exponential_history.hpp"

template <std::size_t kBlocks>
struct DirectBlocks {
    std::uint32_t lags[kBlocks];
    float coefficients[pide::kDirectBlockLags * kBlocks];
};

template <std::size_t kTaps>
constexpr std::size_t direct_block_count(const std::uint32_t (&lags)[kTaps]) {
    return pide::direct_block_count([&](std::size_t d) { return lags[d]; }, kTaps);
}

template <std::size_t kBlocks, std::size_t kTaps>
constexpr DirectBlocks<kBlocks> direct_blocks(const std::uint32_t (&lags)[kTaps], const float (&coefficients)[kTaps]) {
    DirectBlocks<kBlocks> b{};
    pide::fill_direct_blocks(
        kTaps, [&](std::size_t d) { return lags[d]; }, [&](std::size_t d) { return coefficients[d]; }, b.lags,
        b.coefficients);
    return b;
}

/// The tables' view of constant arrays: segments, their real modes and pairs (in segment order),
/// and the blocks of direct taps.
template <std::size_t kSegments, std::size_t kReal, std::size_t kPairs, std::size_t kBlocks>
constexpr pide::ExponentialTables<float> exponential_tables(const pide::ExponentialSegment (&segments)[kSegments],
                                                            const pide::RealMode<float> (&real)[kReal],
                                                            const pide::PairMode<float> (&pairs)[kPairs],
                                                            const DirectBlocks<kBlocks>& blocks) {
    return pide::ExponentialTables<float>{segments, kSegments, real, pairs, blocks.lags, blocks.coefficients, kBlocks};
}
