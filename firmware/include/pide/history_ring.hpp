// pide/history_ring.hpp - sampled histories stored as rings that grow downwards,
// read as two contiguous runs of whole dot blocks (no modulo per tap, no copy
// per step, no tail loop).
//
// A ring of n slots with head h holds lag l (0 = newest) at slot (h + l) mod n.
// It is stored in n + 7 words: words n..n+6 mirror words 0..6 (refreshed
// after every push, ring_refresh_mirror), and its coefficient table, in lag
// order, is padded with zeros to P = ceil8(n) entries (c[n..P-1] = 0):
//
//     word:  0 .. e-1 | e ....... h-1 | h ........ n-1 | n .. n+6
//     lag:            | run 2: L..    | run 1: 0..     | mirror of words 0..6
//
//     run 1 = lags 0 .. L-1   at words h .. h+L-1          L = ceil8(n - h)
//     run 2 = lags L .. P-1   at words e .. h+P-n-1        e = h + L - n
//
// Run 1 reads on into the mirror where h + L > n; run 2 may read a few words
// past h-1 (into slots of newer lags, or the mirror). Both runs are whole
// blocks of 8 (L and P are multiples of 8) and together always P taps,
// whatever h; the highest word read is n+6. The lags n..P-1 meet zero
// coefficients, so the words they read only need to be finite, which every
// stored value is. A ring of rows (width w) is the same ring on n*w scalars
// with head h*w. The ring needs n >= 1; the mirror copy runs forwards, so it
// is right for n < 7 too (a mirror word then repeats an earlier mirror word).
//
// Short rings (at most kSelectedRingBlocks blocks, the portable kernel) are
// read in one loop of P/8 blocks whose read pointer moves to run 2 at block
// L/8 (a select, not a branch): the same blocks, lanes and order, but a trip
// count that does not move with the head, so a host CPU does not mispredict
// the end of each run. The select puts two cycles per block on the pointer's
// chain, which costs more than those mispredictions in long rings; they and
// the Cortex-M kernel in assembly (PIDE_DOT_BLOCKS_IN_ASM: no branch
// predictor, 12 instructions per block) read the two runs as two loops.
//
// Constant time: on the Cortex-M4F the two loops are one block of assembly
// (accumulate_two_runs, dot_product.hpp) that enters each loop through a cbz,
// so a read takes 12 P/8 instructions plus the same few at every head, an
// empty run included (it costs its cbz, as a full one does). The alternative,
// a fully mirrored ring (every sample stored twice, every window one run),
// would be as constant but doubles the histories' RAM (paper case (i) at
// T = 1 ms: about 14000 words, 56 KB, against 28 KB for the whole controller)
// and stores every sensor row twice per step (M-1 more stores, where the
// 7-word mirror costs 7); the cbz entries cost 2 instructions per ring.
// Figures in docs/results.md (host time of the outlet step, target
// instructions per step).
#pragma once

#include <cstddef>

#include "pide/dot_product.hpp"

namespace pide {

/// Rings of at most this many blocks of taps are read in one loop (above).
inline constexpr std::size_t kSelectedRingBlocks = 64;

/// Words past the n slots that mirror the first ones.
inline constexpr std::size_t kRingMirrorWords = kDotBlock - 1;

constexpr std::size_t round_up_to_block(std::size_t n) noexcept { return (n + kDotBlock - 1) / kDotBlock * kDotBlock; }
/// Words of storage for a ring of n slots.
constexpr std::size_t ring_storage_words(std::size_t n) noexcept { return n + kRingMirrorWords; }
/// Entries of the zero-padded coefficient table of a ring of n slots.
constexpr std::size_t ring_coefficient_words(std::size_t n) noexcept { return round_up_to_block(n); }

/// (head - 1) mod slots, as (head + slots - 1) less slots unless that wraps below slots: the
/// form compilers turn into a select (a branch on head == 0 would cost other instructions at the wrap).
constexpr std::size_t ring_previous_slot(std::size_t head, std::size_t slots) noexcept {
    const std::size_t unwrapped = head + slots - 1;
    return unwrapped >= slots ? unwrapped - slots : unwrapped;
}

/// Words n..n+6 <- words 0..6 (after any write to the first 7 slots).
template <class Scalar>
inline void ring_refresh_mirror(Scalar* ring, std::size_t n) noexcept {
    for (std::size_t i = 0; i < kRingMirrorWords; ++i) ring[n + i] = ring[i];
}

/// acc += sum_{l<n} c[l] * (lag l of the ring of n slots whose head is `head`);
/// c has ring_coefficient_words(n) entries, zero from c[n] on; ring has ring_storage_words(n).
template <class Scalar>
inline void ring_accumulate(DotLanes<Scalar>& acc, const Scalar* c, const Scalar* ring, std::size_t n,
                            std::size_t head) noexcept {
    const std::size_t first = round_up_to_block(n - head);
    const std::size_t padded = round_up_to_block(n);
    const Scalar* run_2 = ring + (head + first - n);
#if !defined(PIDE_DOT_BLOCKS_IN_ASM)
    if (padded <= kSelectedRingBlocks * kDotBlock) {
        const Scalar* block = ring + head;
        for (std::size_t tap = 0; tap < padded; tap += kDotBlock, block += kDotBlock) {
            block = tap == first ? run_2 : block;
            accumulate_blocks(acc, c + tap, block, 1);
        }
        return;
    }
#endif
    accumulate_two_runs(acc, c, ring + head, first / kDotBlock, run_2, (padded - first) / kDotBlock);
}

}  // namespace pide
