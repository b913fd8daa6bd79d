// pide/exponential_segment.hpp - one segment of exponential-sum history
// coefficients (the lags it covers, its block length and mode counts) and the
// encoded form a generated header stores (C++17, constexpr, no includes
// beyond <cstddef>/<cstdint>, so that pide/gains_format.hpp can check it).
// The recursion itself is pide/exponential_history.hpp.
#pragma once

#include <cstddef>
#include <cstdint>

namespace pide {

/// Words of a real mode's state before its block sums: S_r, P, R, R_latched, Z, D, Z_low, P_low.
inline constexpr std::size_t kRealHeadWords = 8;
/// Complex words of a pair's state before its block sums: S_r, P, R, R_latched, Z, D, Z_low.
inline constexpr std::size_t kPairHeadWords = 7;

/// RAM words per segment of the recursion's schedule (ExponentialBuffers::phases): the block
/// position p and the current block's slot, then the segment's constants B, e - 1 (the rebuild's
/// position), B - (n - 1) (the first Horner position) and n + 1 (the slots), set by reset.
inline constexpr std::size_t kSegmentPhaseWords = 6;

/// Where a segment's parts sit in its state words (layout of exponential_history.hpp): the real
/// modes' head words from 0 on, the pairs' from pair_heads, the real modes' Q slots from
/// real_slots, the pairs' from pair_slots; words in all.
struct SegmentStateLayout {
    std::size_t pair_heads, real_slots, pair_slots, words;
};

/// The layout of a segment of reals real modes and pairs complex pairs with slots = n + 1 Q slots.
constexpr SegmentStateLayout segment_state_layout(std::size_t reals, std::size_t pairs, std::size_t slots) {
    const std::size_t pair_heads = kRealHeadWords * reals;
    const std::size_t real_slots = pair_heads + 2 * kPairHeadWords * pairs;
    const std::size_t pair_slots = real_slots + slots * reals;
    return SegmentStateLayout{pair_heads, real_slots, pair_slots, pair_slots + 2 * slots * pairs};
}

struct ExponentialSegment {
    std::uint32_t first_lag = 0;     ///< lo: ring entry of the newest sample of the window
    std::uint32_t tap_count = 0;     ///< W = n B + e
    std::uint32_t block_length = 1;  ///< B
    std::uint32_t real_mode_count = 0;
    std::uint32_t pair_mode_count = 0;

    constexpr std::uint32_t whole_blocks() const { return (tap_count - 1) / block_length; }            ///< n
    constexpr std::uint32_t lead_length() const { return tap_count - whole_blocks() * block_length; }  ///< e
    constexpr std::uint32_t block_slots() const { return whole_blocks() + 1; }
    /// Where its parts sit in its state words.
    constexpr SegmentStateLayout state_layout() const {
        return segment_state_layout(real_mode_count, pair_mode_count, block_slots());
    }
    constexpr std::size_t state_words() const { return state_layout().words; }
    /// The rules the recursion needs (W > B, so n >= 1; n - 1 <= B; at least one mode).
    constexpr bool valid() const {
        return block_length >= 1 && tap_count > block_length && whole_blocks() <= block_length + 1 &&
               real_mode_count + pair_mode_count >= 1;
    }
};

// Encoded form (a generated header's history-sum table, Scalar words; the
// integers are exact in float up to 2^24):
//
//     [ S | D | S x (lo, W, B, real count, pair count) | modes | D direct lags ]
//     modes, segment by segment: real (z, a), then pair (Re z, Im z, Re a, Im a)
//
// (a pair's a as in 2 Re(a z^m)), the direct lags increasing. The direct taps
// take their coefficients from the law's full coefficient table.
struct EncodedHistoryCounts {
    std::size_t segments = 0, real_modes = 0, pair_modes = 0, direct = 0, words = 0, state_words = 0;
    std::size_t direct_blocks = 0;  ///< blocks of kDirectBlockLags lags the direct taps fall into
    bool valid = false;  ///< the layout fits the words, every segment obeys its rules and reads below ring_entries,
                         ///< the direct lags increase
};

/// Consecutive lags per block of direct taps (the dot kernel's block, pide/dot_product.hpp).
inline constexpr std::size_t kDirectBlockLags = 8;

/// The blocks that increasing lags fall into: a block starts at the first lag the previous
/// block does not cover and covers kDirectBlockLags lags from it.
template <class Lag>
constexpr std::size_t direct_block_count(const Lag& lag_at, std::size_t count) {
    std::size_t blocks = 0;
    std::size_t end = 0;  // one past the last lag of the current block
    for (std::size_t d = 0; d < count; ++d) {
        const std::size_t lag = lag_at(d);
        if (blocks != 0 && lag < end) continue;
        ++blocks;
        end = lag + kDirectBlockLags;
    }
    return blocks;
}

template <class Scalar>
constexpr std::size_t encoded_integer(const Scalar* words, std::size_t i) {
    const double v = static_cast<double>(words[i]);
    return v >= 0.0 && v < 16777216.0 ? static_cast<std::size_t>(v) : 16777216u;
}

template <class Scalar>
constexpr ExponentialSegment encoded_segment(const Scalar* words, std::size_t s) {
    const std::size_t at = 2 + 5 * s;
    return ExponentialSegment{static_cast<std::uint32_t>(encoded_integer(words, at)),
                              static_cast<std::uint32_t>(encoded_integer(words, at + 1)),
                              static_cast<std::uint32_t>(encoded_integer(words, at + 2)),
                              static_cast<std::uint32_t>(encoded_integer(words, at + 3)),
                              static_cast<std::uint32_t>(encoded_integer(words, at + 4))};
}

/// The counts of an encoded table of `count` words for a ring of ring_entries entries.
template <class Scalar>
constexpr EncodedHistoryCounts encoded_history_counts(const Scalar* words, std::size_t count,
                                                      std::size_t ring_entries) {
    EncodedHistoryCounts c;
    if (count < 2) return c;
    c.segments = encoded_integer(words, 0);
    c.direct = encoded_integer(words, 1);
    if (c.segments > count || 2 + 5 * c.segments > count) return c;
    for (std::size_t s = 0; s < c.segments; ++s) {
        const ExponentialSegment g = encoded_segment(words, s);
        if (!g.valid() || static_cast<std::size_t>(g.first_lag) + g.tap_count >= ring_entries) return c;
        c.real_modes += g.real_mode_count;
        c.pair_modes += g.pair_mode_count;
        c.state_words += g.state_words();
    }
    c.words = 2 + 5 * c.segments + 2 * c.real_modes + 4 * c.pair_modes + c.direct;
    if (c.words != count) return c;
    const auto lag_at = [&](std::size_t d) { return encoded_integer(words, count - c.direct + d); };
    for (std::size_t d = 0; d < c.direct; ++d)
        if (lag_at(d) >= ring_entries || (d > 0 && lag_at(d) <= lag_at(d - 1))) return c;
    c.direct_blocks = direct_block_count(lag_at, c.direct);
    c.valid = true;
    return c;
}

}  // namespace pide
