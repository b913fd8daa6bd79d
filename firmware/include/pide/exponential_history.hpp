// pide/exponential_history.hpp - a history sum whose coefficients are sums of
// exponentials, evaluated in O(modes) per step by a block recursion at
// constant time (C++17, no libm, no allocation; the fused multiply-add is the
// compiler's builtin where the target has one, VFMA on the Cortex-M4F).
//
// The sum over a ring (history_ring.hpp; entry i = lag i, 0 the newest) is
//
//     H_k = sum_d c_d x[lag_d]                                  direct taps (in blocks of 8 lags)
//         + sum_seg sum_{m<W} Re( sum_j a_j z_j^m ) x[lo + m]   segments lo..lo+W-1
//
// with real poles (a, z real) and complex pairs (one complex mode stands for
// z and its conjugate; its stored residue is 2a). Per mode, y_t = x[lo] at
// step t, and the window sum S_k = sum_{m<W} z^m y_{k-m}, so H = Re(a S).
// A sliding update S <- z S + y_k - z^W y_{k-W} alone lets rounding errors
// grow like |z|^k (some |z| > 1), so each segment is cut into blocks of B
// steps, W = n B + e (n >= 1 whole blocks, 1 <= e <= B, n - 1 <= B; W > B):
//
//     P      <- z P + y_k, reset at each block start        partial block sum
//     Q_q    =  P at the end of block q                     finished block sums (ring of n + 1)
//     R      <- z^B R + Q_{q-n+1+i}, i = 0..n-2             Horner over the finished blocks, one
//                                                           term per step at the block's last n-1 steps
//     S_r    =  P + z^e Q_{q-1} + z^(e+B) R_latched         at block position e - 1 (rebuild)
//     S      =  Z S_r + D,  Z <- z Z,  D <- z D + y_k - z^W y_{k-W}   (Z = 1, D = 0 at the rebuild)
//
// R_latched is R at the end of the previous block, Horner over Q_{q-n}..Q_{q-2}.
// Keeping the rebuilt S_r apart from the small slide correction D keeps the
// slide's rounding relative to D, not to S. Roundings that repeat identically
// in every block (the same positions, the same powers) add up over the window
// instead of averaging out, so in float:
// - a real mode's P is carried in two words, P + P_low: the rounding of the
//   product z P (a fused multiply-add recovers it) and of the sum (TwoSum) go
//   to P_low, and Q_q = P + P_low (compensated_partial_sum());
// - z^B is kept as two words, z_block + z_block_low, in the Horner step;
// - Z is carried as an unevaluated sum Z + Z_low, the rounding of each
//   product z Z recovered by fused multiply-adds (compensated_power());
// - the Horner step, the rebuild, the slide, the pair's partial sum and the
//   output a S added to H are chains of fused multiply-adds.
// On paper case (i)'s fitted tables the worst float error is then 0.79 to
// 1.12 times the direct float FIR's (docs/results.md section 10). A rounding
// error lives at most W + B steps and grows at most |z|^B. Every step
// executes the same instructions: all updates run at every position, and
// which one is kept is a select (finite.hpp; on Thumb-2 a conditional move in
// an IT block), never a branch on the data or the position. A select (not a
// multiplication by 0) drops the old values, so an overflowed sum is flushed
// W + B steps after its cause. On the Cortex-M4F the mode steps are the
// assembly kernels of exponential_mode_kernels.hpp, bit-identical to the
// portable ones here.
//
// fused_multiply_add is the compiler's builtin where the target has a fast
// fused multiply-add (__FP_FAST_FMAF; VFMA on the Cortex-M4F, FMA3 on x86-64
// built with -mfma), one instruction. Elsewhere (a plain x86-64 host build)
// it forms a b + c in double: the product is exact, so the roundings it
// recovers are exact as well, and the value differs from the fused one only
// where the double sum falls on a float halfway point. With a double FPU that
// is a few instructions and no library call; a core without one would call
// the compiler's double helpers (slow, and not of constant time): there the
// direct sums are the choice (history_sums = direct).
//
// The direct taps are summed in blocks of kDirectBlockLags = 8 consecutive
// ring entries into the dot kernel's lanes (dot_product.hpp; on the Cortex-M4F
// all blocks in one loop of assembly): one wrap per block, the ring's mirror
// words holding the entries past its end, zero coefficients where an entry of
// a block is no direct tap (the rings hold finite values only: the controller
// stores no inf or NaN).
//
// Flash (per segment): ExponentialSegment, RealMode/PairMode constants (the
// powers z, z^B, z^W, z^e, z^(e+B), the residue and z^B's low word, rounded
// from double); per block of direct taps its first lag and 8 coefficients.
// RAM, per segment (r real modes, c pairs; a real word each, a complex word
// re, im each for a pair):
//
//     real heads [r][8]: S_r | P | R | R_latched | Z | D | Z_low | P_low
//     pair heads [c][7]: S_r | P | R | R_latched | Z | D | Z_low
//     real Q [n + 1][r], then pair Q [n + 1][c]: slot-major, so that the modes of a
//                        segment read and write consecutive entries of a slot
//     segments in order;
//     phases[6 s ..]: block position p (0..B-1), slot of the current block, B, e - 1,
//                     B - (n - 1), n + 1 (kSegmentPhaseWords; the constants set by reset)
//
// y_{k-W} = x[lo + W] is read from the ring, which therefore holds lag lo + W.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "pide/dot_product.hpp"
#include "pide/exponential_mode_kernels.hpp"
#include "pide/exponential_segment.hpp"
#include "pide/finite.hpp"

namespace pide {

template <class Scalar>
struct ComplexValue {
    Scalar re = Scalar(0);
    Scalar im = Scalar(0);
};

/// A real pole z with residue a (coefficient of lag lo + m: a z^m).
template <class Scalar>
struct RealMode {
    Scalar z, z_block, z_window, z_lead, z_lead_block, residue;  ///< z, z^B, z^W, z^e, z^(e+B), a
    Scalar z_block_low;  ///< z^B - z_block, rounded (the Horner step's second word)
};

/// A complex pair z, conj(z) with residue a, conj(a) (lag lo + m: 2 Re(a z^m)); residue = 2a.
/// (The order is the one the assembly kernel reads, exponential_mode_kernels.hpp.)
template <class Scalar>
struct PairMode {
    ComplexValue<Scalar> z, z_block, z_block_low, z_lead, z_lead_block, z_window, residue;
};

/// The constant part (flash): segments, their modes in segment order, direct taps.
template <class Scalar>
struct ExponentialTables {
    const ExponentialSegment* segments = nullptr;
    std::size_t segment_count = 0;
    const RealMode<Scalar>* real_modes = nullptr;  ///< sum of real_mode_count entries
    const PairMode<Scalar>* pair_modes = nullptr;  ///< sum of pair_mode_count entries
    /// Direct taps in blocks of kDirectBlockLags consecutive ring entries: block b covers entries
    /// direct_block_lags[b] + i with coefficients direct_block_coefficients[8 b + i] (0 where
    /// an entry is no direct tap).
    const std::uint32_t* direct_block_lags = nullptr;
    const Scalar* direct_block_coefficients = nullptr;
    std::size_t direct_blocks = 0;
};

/// The blocks of direct taps at increasing lags lag_at(d) with coefficients coefficient_at(d),
/// d < count: block_lags holds direct_block_count(lag_at, count) entries, block_coefficients
/// kDirectBlockLags times as many.
template <class Scalar, class LagAt, class CoefficientAt>
constexpr void fill_direct_blocks(std::size_t count, const LagAt& lag_at, const CoefficientAt& coefficient_at,
                                  std::uint32_t* block_lags, Scalar* block_coefficients) {
    std::size_t block = 0;
    for (std::size_t d = 0; d < count; ++d) {
        const auto lag = static_cast<std::uint32_t>(lag_at(d));
        if (block != 0 && lag < block_lags[block - 1]) return;  // not increasing: a broken table, left incomplete
        if (block == 0 || lag >= block_lags[block - 1] + kDirectBlockLags) {
            block_lags[block] = lag;
            for (std::size_t i = 0; i < kDirectBlockLags; ++i)
                block_coefficients[kDirectBlockLags * block + i] = Scalar(0);
            ++block;
        }
        block_coefficients[kDirectBlockLags * (block - 1) + (lag - block_lags[block - 1])] =
            static_cast<Scalar>(coefficient_at(d));
    }
}

/// The mutable part (RAM).
template <class Scalar>
struct ExponentialBuffers {
    Scalar* modes = nullptr;          ///< exponential_state_words(segments) words
    std::uint32_t* phases = nullptr;  ///< kSegmentPhaseWords * segment_count words
};

constexpr std::size_t exponential_state_words(const ExponentialSegment* segments, std::size_t count) {
    std::size_t words = 0;
    for (std::size_t s = 0; s < count; ++s) words += segments[s].state_words();
    return words;
}

/// z^k in double (k >= 0, by squaring).
constexpr ComplexValue<double> complex_power(ComplexValue<double> z, std::uint64_t k) {
    ComplexValue<double> r{1.0, 0.0};
    while (k != 0) {
        if (k & 1u) r = ComplexValue<double>{r.re * z.re - r.im * z.im, r.re * z.im + r.im * z.re};
        z = ComplexValue<double>{z.re * z.re - z.im * z.im, 2.0 * z.re * z.im};
        k >>= 1;
    }
    return r;
}

/// The constants of a complex pair with pole z and residue a (coefficient of lag lo + m:
/// 2 Re(a z^m)): powers formed in double from z as given, then rounded to Scalar.
template <class Scalar>
constexpr PairMode<Scalar> make_pair_mode(ComplexValue<double> z, ComplexValue<double> a, const ExponentialSegment& g) {
    auto rounded = [](ComplexValue<double> v) {
        return ComplexValue<Scalar>{static_cast<Scalar>(v.re), static_cast<Scalar>(v.im)};
    };
    const ComplexValue<double> block = complex_power(z, g.block_length);
    const ComplexValue<Scalar> block_high = rounded(block);
    return PairMode<Scalar>{rounded(z),
                            block_high,
                            rounded(ComplexValue<double>{block.re - static_cast<double>(block_high.re),
                                                         block.im - static_cast<double>(block_high.im)}),
                            rounded(complex_power(z, g.lead_length())),
                            rounded(complex_power(z, static_cast<std::uint64_t>(g.lead_length()) + g.block_length)),
                            rounded(complex_power(z, g.tap_count)),
                            rounded(ComplexValue<double>{2.0 * a.re, 2.0 * a.im})};
}

/// The constants of a real pole z with residue a (lag lo + m: a z^m).
template <class Scalar>
constexpr RealMode<Scalar> make_real_mode(double z, double a, const ExponentialSegment& g) {
    const PairMode<Scalar> c =
        make_pair_mode<Scalar>(ComplexValue<double>{z, 0.0}, ComplexValue<double>{0.5 * a, 0.0}, g);
    return RealMode<Scalar>{c.z.re,       c.z_block.re,    c.z_window.re, c.z_lead.re, c.z_lead_block.re,
                            c.residue.re, c.z_block_low.re};
}

namespace detail {

/// take ? b : a on integers, without a branch (take is 0 or 1).
constexpr std::uint32_t select_u32(std::uint32_t take, std::uint32_t a, std::uint32_t b) noexcept {
    const std::uint32_t mask = 0u - take;
    return (a & ~mask) | (b & mask);
}
/// 1 when a == b, else 0.
constexpr std::uint32_t equal_bit(std::uint32_t a, std::uint32_t b) noexcept {
    const std::uint32_t x = a ^ b;
    return ((x | (0u - x)) >> 31) ^ 1u;
}
/// 1 when a < b, for a, b < 2^31.
constexpr std::uint32_t below_bit(std::uint32_t a, std::uint32_t b) noexcept { return (a - b) >> 31; }

/// Ring entry i (lag i) of a ring of n slots with head `head` (i < n).
template <class Scalar>
inline const Scalar& ring_entry(const Scalar* ring, std::size_t n, std::size_t head, std::size_t i) noexcept {
    // The wrap by an integer mask (on Thumb-2 a conditional subtraction), not a branch: the same
    // instructions at every head.
    auto slot = static_cast<std::uint32_t>(head + i);
    const auto slots = static_cast<std::uint32_t>(n);
#if PIDE_THUMB2_SELECTS
    __asm__("cmp %[slot], %[slots]\n\tit hs\n\tsubhs %[slot], %[slot], %[slots]"
            : [slot] "+r"(slot)
            : [slots] "r"(slots)
            : "cc");
    return ring[slot];
#else
    return ring[slot - select_u32(below_bit(opaque(slot), slots) ^ 1u, 0u, slots)];
#endif
}

/// The direct taps, block by block (one wrap per block; the ring's mirror words hold the
/// entries past its end, and the zero coefficients of a block meet finite entries only).
template <class Scalar>
inline Scalar direct_sum(const ExponentialTables<Scalar>& t, const Scalar* ring, std::size_t n,
                         std::size_t head) noexcept {
    DotLanes<Scalar> lanes;
    for (std::size_t b = 0; b < t.direct_blocks; ++b)
        accumulate_blocks(lanes, t.direct_block_coefficients + kDirectBlockLags * b,
                          &ring_entry(ring, n, head, t.direct_block_lags[b]), 1);
    return lanes_total(lanes);
}

#if PIDE_DOT_BLOCKS_IN_ASM
/// The same on the Cortex-M4F (float, hard-float ABI): one loop of assembly over the blocks,
/// each its lag, the wrap as a conditional subtraction, two vldmia and 8 vfma into the dot
/// kernel's lanes 0-3 (dot_product.hpp), 18 instructions per block of 8 taps.
inline float direct_sum(const ExponentialTables<float>& t, const float* ring, std::size_t n,
                        std::size_t head) noexcept {
    DotLanes<float> acc;
    const float* coefficients = t.direct_block_coefficients;
    const std::uint32_t* lags = t.direct_block_lags;
    std::size_t blocks = t.direct_blocks;
    const float* entry;
    __asm__ volatile(
        "cbz %[blocks], 2f\n\t"
        "1:\n\t"
        "ldr %[entry], [%[lags]], #4\n\t"
        "add %[entry], %[entry], %[head]\n\t"
        "cmp %[entry], %[n]\n\t"
        "it hs\n\t"
        "subhs %[entry], %[entry], %[n]\n\t"
        "add %[entry], %[ring], %[entry], lsl #2\n\t"
        "vldmia %[c]!, {s8-s15}\n\t"
        "vldmia %[entry], {s16-s23}\n\t"
        "vfma.f32 %[s0], s8, s16\n\t"
        "vfma.f32 %[s1], s9, s17\n\t"
        "vfma.f32 %[s2], s10, s18\n\t"
        "vfma.f32 %[s3], s11, s19\n\t"
        "vfma.f32 %[s0], s12, s20\n\t"
        "vfma.f32 %[s1], s13, s21\n\t"
        "vfma.f32 %[s2], s14, s22\n\t"
        "vfma.f32 %[s3], s15, s23\n\t"
        "subs %[blocks], %[blocks], #1\n\t"
        "bne 1b\n\t"
        "2:"
        : [c] "+r"(coefficients), [lags] "+r"(lags), [blocks] "+l"(blocks), [entry] "=&r"(entry),
          [s0] "+t"(acc.lane[0]), [s1] "+t"(acc.lane[1]), [s2] "+t"(acc.lane[2]), [s3] "+t"(acc.lane[3])
        : [ring] "r"(ring), [n] "r"(n), [head] "r"(head)
        : "cc", "memory", "s8", "s9", "s10", "s11", "s12", "s13", "s14", "s15", "s16", "s17", "s18", "s19", "s20",
          "s21", "s22", "s23");
    return lanes_total(acc);
}
#endif

/// What a segment does at this step (same for all its modes).
struct SegmentStep {
    std::uint32_t start;     ///< 1 at block position 0
    std::uint32_t rebuild;   ///< 1 at block position e - 1
    std::uint32_t horner;    ///< 1 when this position adds a finished block to R
    std::uint32_t slot;      ///< slot of the current block
    std::uint32_t previous;  ///< slot of the previous block
    std::uint32_t term;      ///< slot Horner reads (any slot when horner is 0)
    std::uint32_t slots;     ///< n + 1
    std::uint32_t flags;     ///< start, rebuild, horner in bits 31, 30, 29 (the APSR's N, Z, C)
};

/// The next step's position and flags from the schedule words of a segment (kSegmentPhaseWords).
inline SegmentStep advance_segment(std::uint32_t* phase) noexcept {
#if PIDE_THUMB2_SELECTS
    // Thumb-2: the selects as conditional instructions in IT blocks (the same instructions at
    // every position), the flags set as bits of one word; the portable integer masks below give
    // the same values.
    std::uint32_t p = phase[0], slot = phase[1];
    const std::uint32_t b = phase[2], rebuild_position = phase[3], horner_from = phase[4], slots = phase[5];
    std::uint32_t flags, previous, term;
    __asm__(
        "adds %[p], %[p], #1\n\t"
        "movs %[flags], #0\n\t"
        "cmp %[p], %[b]\n\t"
        "ittt eq\n\t"
        "moveq %[p], #0\n\t"
        "addeq %[slot], %[slot], #1\n\t"
        "moveq %[flags], #0x80000000\n\t"
        "cmp %[slot], %[slots]\n\t"
        "it eq\n\t"
        "moveq %[slot], #0\n\t"
        "cmp %[p], %[rebuild_position]\n\t"
        "it eq\n\t"
        "orreq %[flags], %[flags], #0x40000000\n\t"
        "subs %[previous], %[slot], #1\n\t"
        "it mi\n\t"
        "addmi %[previous], %[previous], %[slots]\n\t"
        "mov %[term], %[slot]\n\t"
        "cmp %[p], %[horner_from]\n\t"
        "itttt hs\n\t"
        "orrhs %[flags], %[flags], #0x20000000\n\t"
        "addhs %[term], %[term], #2\n\t"
        "addhs %[term], %[term], %[p]\n\t"
        "subhs %[term], %[term], %[horner_from]\n\t"
        "cmp %[term], %[slots]\n\t"
        "it hs\n\t"
        "subhs %[term], %[term], %[slots]"
        : [p] "+r"(p), [slot] "+r"(slot), [flags] "=&r"(flags), [previous] "=&r"(previous), [term] "=&r"(term)
        : [b] "r"(b), [rebuild_position] "r"(rebuild_position), [horner_from] "r"(horner_from), [slots] "r"(slots)
        : "cc");
    phase[0] = p;
    phase[1] = slot;
    return SegmentStep{flags >> 31, (flags >> 30) & 1u, (flags >> 29) & 1u, slot, previous, term, slots, flags};
#else
    const std::uint32_t b = phase[2];
    const std::uint32_t rebuild_position = phase[3];
    const std::uint32_t horner_from = phase[4];
    const std::uint32_t slots = phase[5];
    std::uint32_t p = phase[0] + 1;
    const std::uint32_t start = equal_bit(p, b);
    p = select_u32(start, p, 0);
    std::uint32_t slot = phase[1] + start;
    slot = select_u32(equal_bit(slot, slots), slot, 0);
    phase[0] = p;
    phase[1] = slot;
    SegmentStep s{};
    s.start = start;
    s.rebuild = equal_bit(p, rebuild_position);
    s.horner = below_bit(p, horner_from) ^ 1u;
    s.slot = slot;
    s.previous = select_u32(equal_bit(slot, 0), slot - 1, slots - 1);
    // Term i = p - (B - (n-1)) is block q-n+1+i, at slot (slot + 2 + i) mod (n + 1).
    std::uint32_t term = select_u32(s.horner, slot, slot + 2 + p - horner_from);
    s.term = select_u32(below_bit(term, slots) ^ 1u, term, term - slots);
    s.slots = slots;
    s.flags = (s.start << 31) | (s.rebuild << 30) | (s.horner << 29);
    return s;
#endif
}

/// a b + c rounded once for float (the FPU's fused multiply-add: VFMA on the Cortex-M4F), or
/// without one formed in double (the header comment); for double plain a b + c (double's
/// roundings are far below float's, and a double fma would be libm's on the Cortex-M4F), so
/// that there the low words stay about 0.
inline float fused_multiply_add(float a, float b, float c) noexcept {
#if defined(__FP_FAST_FMAF) || defined(__ARM_FEATURE_FMA) || defined(__FMA__)
    return __builtin_fmaf(a, b, c);
#else
    return static_cast<float>(static_cast<double>(a) * static_cast<double>(b) + static_cast<double>(c));
#endif
}
inline double fused_multiply_add(double a, double b, double c) noexcept { return a * b + c; }

/// The next power z (Z + Z_low): Z <- fl(z Z), Z_low <- z Z_low + (z Z - fl(z Z)).
template <class Scalar>
struct CompensatedPower {
    Scalar high, low;
};
template <class Scalar>
inline CompensatedPower<Scalar> compensated_power(Scalar z, Scalar high, Scalar low) noexcept {
    const Scalar next = z * high;
    return {next, fused_multiply_add(z, low, fused_multiply_add(z, high, -next))};
}

template <class Scalar>
inline ComplexValue<Scalar> complex_mul(const ComplexValue<Scalar>& a, const ComplexValue<Scalar>& b) noexcept {
    return ComplexValue<Scalar>{a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
template <class Scalar>
inline ComplexValue<Scalar> complex_add(const ComplexValue<Scalar>& a, const ComplexValue<Scalar>& b) noexcept {
    return ComplexValue<Scalar>{a.re + b.re, a.im + b.im};
}
template <class Scalar>
inline ComplexValue<Scalar> complex_select(std::uint32_t take, const ComplexValue<Scalar>& a,
                                           const ComplexValue<Scalar>& b) noexcept {
    return ComplexValue<Scalar>{select_fallback(take, a.re, b.re), select_fallback(take, a.im, b.im)};
}

/// a b + c for complex values, as four fused multiply-adds: Re = Re a Re b + (-Im a Im b + Re c),
/// Im = Re a Im b + (Im a Re b + Im c).
template <class Scalar>
inline ComplexValue<Scalar> complex_fma(const ComplexValue<Scalar>& a, const ComplexValue<Scalar>& b,
                                        const ComplexValue<Scalar>& c) noexcept {
    return ComplexValue<Scalar>{fused_multiply_add(a.re, b.re, fused_multiply_add(-a.im, b.im, c.re)),
                                fused_multiply_add(a.re, b.im, fused_multiply_add(a.im, b.re, c.im))};
}

/// P <- z P + y in two words, P + P_low: the rounding of the product (a fused multiply-add)
/// and of the sum (TwoSum) go to P_low, which carries them on as z P_low + (both). Returns
/// P + P_low rounded, the block sum as stored.
template <class Scalar>
inline Scalar compensated_partial_sum(Scalar z, Scalar kept, Scalar kept_low, Scalar y, Scalar& high,
                                      Scalar& low) noexcept {
    const Scalar product = z * kept;
    const Scalar product_error = fused_multiply_add(z, kept, -product);
    const Scalar sum = product + y;
    const Scalar y_virtual = sum - product;
    const Scalar sum_error = (product - (sum - y_virtual)) + (y - y_virtual);
    high = sum;
    low = fused_multiply_add(z, kept_low, product_error + sum_error);
    return sum + low;
}

/// total + Re(a S) of a real mode, S = Z S_r + (Z_low S_r + D).
template <class Scalar>
inline Scalar real_mode_output(const RealMode<Scalar>& m, const Scalar* st, Scalar total) noexcept {
    return fused_multiply_add(m.residue, fused_multiply_add(st[4], st[0], fused_multiply_add(st[6], st[0], st[5])),
                              total);
}

/// One real mode's step (head words st, Q slot i at q[i q_stride]); returns total + Re(a S).
template <class Scalar>
[[gnu::always_inline]] inline Scalar real_mode_step(const RealMode<Scalar>& m, Scalar* st, Scalar* q,
                                                    std::size_t q_stride, const SegmentStep& s, Scalar y, Scalar y_old,
                                                    Scalar total) noexcept {
    const Scalar partial = compensated_partial_sum(m.z, select_fallback(s.start, st[1], Scalar(0)),
                                                   select_fallback(s.start, st[7], Scalar(0)), y, st[1], st[7]);
    q[s.slot * q_stride] = partial;
    st[3] = select_fallback(s.start, st[3], st[2]);
    const Scalar term = select_fallback(s.horner, Scalar(0), q[s.term * q_stride]);
    const Scalar horner = fused_multiply_add(m.z_block, st[2], fused_multiply_add(m.z_block_low, st[2], term));
    st[2] = select_fallback(s.start, horner, term);
    const Scalar rebuilt =
        fused_multiply_add(m.z_lead_block, st[3], fused_multiply_add(m.z_lead, q[s.previous * q_stride], partial));
    st[0] = select_fallback(s.rebuild, st[0], rebuilt);
    const CompensatedPower<Scalar> power = compensated_power(m.z, st[4], st[6]);
    st[4] = select_fallback(s.rebuild, power.high, Scalar(1));
    st[6] = select_fallback(s.rebuild, power.low, Scalar(0));
    const Scalar slide = fused_multiply_add(m.z, st[5], fused_multiply_add(-m.z_window, y_old, y));
    st[5] = select_fallback(s.rebuild, slide, Scalar(0));
    return real_mode_output(m, st, total);
}

/// Complex value i of state words interleaved re, im (no type punning of the Scalar array).
template <class Scalar>
inline ComplexValue<Scalar> complex_at(const Scalar* words, std::size_t i) noexcept {
    return ComplexValue<Scalar>{words[2 * i], words[2 * i + 1]};
}
template <class Scalar>
inline void set_complex_at(Scalar* words, std::size_t i, const ComplexValue<Scalar>& v) noexcept {
    words[2 * i] = v.re;
    words[2 * i + 1] = v.im;
}

/// The next power z (Z + Z_low) of a pair: Z <- fl(z Z) (Re: fma(Re z, Re Z, -fl(Im z Im Z)),
/// Im: fma(Re z, Im Z, fl(Im z Re Z))), Z_low <- z Z_low + its rounding, recovered by fused
/// multiply-adds to the rounding of the small cross terms Im z Im Z and Im z Re Z.
template <class Scalar>
inline CompensatedPower<ComplexValue<Scalar>> compensated_power(const ComplexValue<Scalar>& z,
                                                                const ComplexValue<Scalar>& high,
                                                                const ComplexValue<Scalar>& low) noexcept {
    const Scalar t = z.im * high.im;
    const Scalar u = z.im * high.re;
    const ComplexValue<Scalar> next{fused_multiply_add(z.re, high.re, -t), fused_multiply_add(z.re, high.im, u)};
    const ComplexValue<Scalar> rounding{
        (fused_multiply_add(z.re, high.re, -next.re) - t) - fused_multiply_add(z.im, high.im, -t),
        (fused_multiply_add(z.re, high.im, -next.im) + u) + fused_multiply_add(z.im, high.re, -u)};
    return {next, complex_fma(z, low, rounding)};
}

/// total + Re(2a S) of a complex pair, S = Z S_r + (Z_low S_r + D).
template <class Scalar>
inline Scalar pair_mode_output(const PairMode<Scalar>& m, const Scalar* st, Scalar total) noexcept {
    const ComplexValue<Scalar> rebuilt_sum = complex_at(st, 0);
    const ComplexValue<Scalar> sum =
        complex_fma(complex_at(st, 4), rebuilt_sum, complex_fma(complex_at(st, 6), rebuilt_sum, complex_at(st, 5)));
    return fused_multiply_add(m.residue.re, sum.re, fused_multiply_add(-m.residue.im, sum.im, total));
}

/// One complex pair's step (words interleaved re, im; head words st, Q slot i the complex word
/// i q_stride of q); returns total + 2 Re(a S).
template <class Scalar>
[[gnu::always_inline]] inline Scalar pair_mode_step(const PairMode<Scalar>& m, Scalar* st, Scalar* q,
                                                    std::size_t q_stride, const SegmentStep& s, Scalar y, Scalar y_old,
                                                    Scalar total) noexcept {
    const ComplexValue<Scalar> zero{};
    const ComplexValue<Scalar> kept = complex_select(s.start, complex_at(st, 1), zero);
    const ComplexValue<Scalar> partial{fused_multiply_add(m.z.re, kept.re, fused_multiply_add(-m.z.im, kept.im, y)),
                                       fused_multiply_add(m.z.re, kept.im, m.z.im * kept.re)};
    set_complex_at(q, s.slot * q_stride, partial);
    set_complex_at(st, 1, partial);
    const ComplexValue<Scalar> latched = complex_select(s.start, complex_at(st, 3), complex_at(st, 2));
    set_complex_at(st, 3, latched);
    const ComplexValue<Scalar> term = complex_select(s.horner, zero, complex_at(q, s.term * q_stride));
    const ComplexValue<Scalar> horner =
        complex_fma(m.z_block, complex_at(st, 2), complex_fma(m.z_block_low, complex_at(st, 2), term));
    set_complex_at(st, 2, complex_select(s.start, horner, term));
    const ComplexValue<Scalar> rebuilt =
        complex_fma(m.z_lead_block, latched, complex_fma(m.z_lead, complex_at(q, s.previous * q_stride), partial));
    const ComplexValue<Scalar> rebuilt_sum = complex_select(s.rebuild, complex_at(st, 0), rebuilt);
    set_complex_at(st, 0, rebuilt_sum);
    const CompensatedPower<ComplexValue<Scalar>> next = compensated_power(m.z, complex_at(st, 4), complex_at(st, 6));
    const ComplexValue<Scalar> power = complex_select(s.rebuild, next.high, ComplexValue<Scalar>{Scalar(1), Scalar(0)});
    const ComplexValue<Scalar> power_low = complex_select(s.rebuild, next.low, zero);
    set_complex_at(st, 4, power);
    set_complex_at(st, 6, power_low);
    const ComplexValue<Scalar> entering{fused_multiply_add(-m.z_window.re, y_old, y), -(m.z_window.im * y_old)};
    const ComplexValue<Scalar> correction =
        complex_select(s.rebuild, complex_fma(m.z, complex_at(st, 5), entering), zero);
    set_complex_at(st, 5, correction);
    return pair_mode_output(m, st, total);
}

}  // namespace detail

/// Decodes a valid encoded table (encoded_history_counts) into the arrays of
/// its counts (c.direct_blocks blocks of direct taps); direct coefficients from coefficients[lag].
template <class Scalar, class Word>
constexpr void decode_history(const Word* words, const EncodedHistoryCounts& c, const Scalar* coefficients,
                              ExponentialSegment* segments, RealMode<Scalar>* real, PairMode<Scalar>* pair,
                              std::uint32_t* block_lags, Scalar* block_coefficients) {
    std::size_t at = 2 + 5 * c.segments;
    for (std::size_t s = 0; s < c.segments; ++s) {
        const ExponentialSegment g = encoded_segment(words, s);
        segments[s] = g;
        for (std::uint32_t k = 0; k < g.real_mode_count; ++k, at += 2)
            *real++ = make_real_mode<Scalar>(static_cast<double>(words[at]), static_cast<double>(words[at + 1]), g);
        for (std::uint32_t k = 0; k < g.pair_mode_count; ++k, at += 4)
            *pair++ =
                make_pair_mode<Scalar>({static_cast<double>(words[at]), static_cast<double>(words[at + 1])},
                                       {static_cast<double>(words[at + 2]), static_cast<double>(words[at + 3])}, g);
    }
    const auto lag_at = [&](std::size_t d) { return encoded_integer(words, at + d); };
    const auto coefficient_at = [&](std::size_t d) { return coefficients[lag_at(d)]; };
    fill_direct_blocks(c.direct, lag_at, coefficient_at, block_lags, block_coefficients);
}

/// All state 0, every segment just before a block start: the state of an all-zero ring.
template <class Scalar>
inline void exponential_reset(const ExponentialTables<Scalar>& t, const ExponentialBuffers<Scalar>& b) noexcept {
    const std::size_t words = exponential_state_words(t.segments, t.segment_count);
    for (std::size_t i = 0; i < words; ++i) b.modes[i] = Scalar(0);
    for (std::size_t s = 0; s < t.segment_count; ++s) {
        const ExponentialSegment& g = t.segments[s];
        std::uint32_t* phase = b.phases + kSegmentPhaseWords * s;
        phase[0] = g.block_length - 1;
        phase[1] = 0;
        phase[2] = g.block_length;
        phase[3] = g.lead_length() - 1;
        phase[4] = g.block_length - (g.whole_blocks() - 1);
        phase[5] = g.block_slots();
    }
}

/// The state that matches the ring's contents (after a preload), as if the
/// ring had been pushed through the recursion; O(W) per mode, not constant time.
/// The next step starts a block (p = B - 1 now, the current block in slot 0).
template <class Scalar>
inline void exponential_prime(const ExponentialTables<Scalar>& t, const ExponentialBuffers<Scalar>& b,
                              const Scalar* ring, std::size_t n, std::size_t head) noexcept {
    exponential_reset(t, b);
    Scalar* st = b.modes;
    std::size_t real_index = 0;
    std::size_t pair_index = 0;
    for (std::size_t si = 0; si < t.segment_count; ++si) {
        const ExponentialSegment& g = t.segments[si];
        const std::size_t blocks = g.whole_blocks();
        const std::size_t slots = g.block_slots();
        // Window sum of entries from..from+count-1 with weights z^0..z^(count-1), Horner from the oldest.
        auto window = [&](const ComplexValue<Scalar>& z, std::size_t from, std::size_t count) {
            ComplexValue<Scalar> acc{};
            for (std::size_t i = count; i-- > 0;) {
                acc = detail::complex_mul(z, acc);
                acc.re += detail::ring_entry(ring, n, head, from + i);
            }
            return acc;
        };
        // Mode state from its pole: S, P, R (R_latched stays 0) and the n finished blocks;
        // block q-j (j = 1..n) sits at slot (1 - j) mod (n + 1) and covers entries lo + (j-1)B...
        // store_head(i, v) sets head word i, store_slot(i, v) the mode's entry of Q slot i.
        auto prime_mode = [&](const ComplexValue<Scalar>& z, const ComplexValue<Scalar>& z_block, auto&& store_head,
                              auto&& store_slot) {
            store_head(0, window(z, g.first_lag, g.tap_count));
            ComplexValue<Scalar> r{};
            for (std::size_t j = blocks; j >= 1; --j) {
                const ComplexValue<Scalar> block = window(z, g.first_lag + (j - 1) * g.block_length, g.block_length);
                store_slot((slots + 1 - j) % slots, block);
                if (j == 1) store_head(1, block);
                // R of the block just finished: Horner over blocks q-n .. q-2, oldest first.
                if (j >= 2) r = detail::complex_add(detail::complex_mul(z_block, r), block);
            }
            store_head(2, r);
            store_head(4, ComplexValue<Scalar>{Scalar(1), Scalar(0)});
        };
        const std::size_t reals = g.real_mode_count, pairs = g.pair_mode_count;
        const SegmentStateLayout layout = g.state_layout();
        for (std::size_t k = 0; k < reals; ++k, ++real_index) {
            const RealMode<Scalar>& m = t.real_modes[real_index];
            Scalar* heads = st + kRealHeadWords * k;
            Scalar* q = st + layout.real_slots + k;
            prime_mode(
                ComplexValue<Scalar>{m.z, Scalar(0)}, ComplexValue<Scalar>{m.z_block, Scalar(0)},
                [heads](std::size_t i, const ComplexValue<Scalar>& v) { heads[i] = v.re; },
                [q, reals](std::size_t i, const ComplexValue<Scalar>& v) { q[i * reals] = v.re; });
        }
        for (std::size_t k = 0; k < pairs; ++k, ++pair_index) {
            const PairMode<Scalar>& m = t.pair_modes[pair_index];
            Scalar* heads = st + layout.pair_heads + 2 * kPairHeadWords * k;
            Scalar* q = st + layout.pair_slots + 2 * k;
            prime_mode(
                m.z, m.z_block,
                [heads](std::size_t i, const ComplexValue<Scalar>& v) { detail::set_complex_at(heads, i, v); },
                [q, pairs](std::size_t i, const ComplexValue<Scalar>& v) { detail::set_complex_at(q, i * pairs, v); });
        }
        st += layout.words;
    }
}

/// H of the current state and ring, without advancing (after exponential_prime); the ring as
/// for exponential_step.
template <class Scalar>
inline Scalar exponential_sum(const ExponentialTables<Scalar>& t, const ExponentialBuffers<Scalar>& b,
                              const Scalar* ring, std::size_t n, std::size_t head) noexcept {
    Scalar total = detail::direct_sum(t, ring, n, head);
    const Scalar* st = b.modes;
    const RealMode<Scalar>* real = t.real_modes;
    const PairMode<Scalar>* pair = t.pair_modes;
    for (std::size_t si = 0; si < t.segment_count; ++si) {
        const ExponentialSegment& g = t.segments[si];
        const Scalar* heads = st;
        for (std::uint32_t k = 0; k < g.real_mode_count; ++k, ++real, heads += kRealHeadWords)
            total = detail::real_mode_output(*real, heads, total);
        for (std::uint32_t k = 0; k < g.pair_mode_count; ++k, ++pair, heads += 2 * kPairHeadWords)
            total = detail::pair_mode_output(*pair, heads, total);
        st += g.state_words();
    }
    return total;
}

namespace detail {

/// The modes of one segment (its state words from st on; st ends past them): the portable
/// steps, or the assembly kernels (exponential_mode_kernels.hpp) with kKernels on a target that
/// has them.
template <bool kKernels, class Scalar>
[[gnu::always_inline]] inline Scalar segment_modes_step(const ExponentialSegment& g, const SegmentStep& s,
                                                        const RealMode<Scalar>*& real, const PairMode<Scalar>*& pair,
                                                        Scalar*& st, Scalar y, Scalar y_old, Scalar total) noexcept {
    // segment_state_layout() from the slot count the schedule keeps (no division), written as one
    // chain of offsets: the form the compiler keeps in the fewest registers here.
    const std::uint32_t reals = g.real_mode_count, pairs = g.pair_mode_count;
    Scalar* const real_q = st + kRealHeadWords * reals + 2 * kPairHeadWords * pairs;
    Scalar* const pair_q = real_q + s.slots * reals;
    Scalar* const end = pair_q + 2 * s.slots * pairs;
#if PIDE_EXPONENTIAL_MODES_IN_ASM
    if constexpr (kKernels && std::is_same_v<Scalar, float>) {
        const ModeKernelSlots<float> real_slots{s.flags, real_q + s.slot * reals, real_q + s.term * reals,
                                                real_q + s.previous * reals};
        const ModeKernelSlots<float> pair_slots{s.flags, pair_q + 2 * s.slot * pairs, pair_q + 2 * s.term * pairs,
                                                pair_q + 2 * s.previous * pairs};
        // The constants as the flat float words the kernels read (no element is named, so a
        // table without real modes or pairs passes its pointer as it is).
        static_assert(sizeof(RealMode<float>) == 7 * sizeof(float) && sizeof(PairMode<float>) == 14 * sizeof(float),
                      "the kernels' constant strides");
        const float* constants = reinterpret_cast<const float*>(real);
        real_modes_kernel(constants, st, reals, real_slots, y, y_old, total);
        constants = reinterpret_cast<const float*>(pair);
        pair_modes_kernel(constants, st, pairs, pair_slots, y, y_old, total);
        real += reals;
        pair += pairs;
        st = end;
        return total;
    }
#endif
    for (std::uint32_t k = 0; k < reals; ++k, ++real, st += kRealHeadWords)
        total = real_mode_step(*real, st, real_q + k, reals, s, y, y_old, total);
    for (std::uint32_t k = 0; k < pairs; ++k, ++pair, st += 2 * kPairHeadWords)
        total = pair_mode_step(*pair, st, pair_q + 2 * k, pairs, s, y, y_old, total);
    st = end;
    return total;
}

}  // namespace detail

/// One step, after the newest sample was pushed into the ring (entry 0):
/// advances every segment and returns H_k (the direct taps included). The
/// ring: ring_storage_words(n) words with a refreshed mirror and finite
/// entries (history_ring.hpp; the blocks of direct taps read the mirror and
/// multiply entries by their zero coefficients), as the controller keeps it.
/// kKernels = false keeps the portable mode steps on a target with the
/// assembly kernels (for the test that compares the two).
template <class Scalar, bool kKernels = true>
inline Scalar exponential_step(const ExponentialTables<Scalar>& t, const ExponentialBuffers<Scalar>& b,
                               const Scalar* ring, std::size_t n, std::size_t head) noexcept {
    Scalar total = detail::direct_sum(t, ring, n, head);
    Scalar* st = b.modes;
    const RealMode<Scalar>* real = t.real_modes;
    const PairMode<Scalar>* pair = t.pair_modes;
    for (std::size_t si = 0; si < t.segment_count; ++si) {
        const ExponentialSegment& g = t.segments[si];
        const detail::SegmentStep s = detail::advance_segment(b.phases + kSegmentPhaseWords * si);
        const Scalar y = detail::ring_entry(ring, n, head, g.first_lag);
        const Scalar y_old = detail::ring_entry(ring, n, head, static_cast<std::size_t>(g.first_lag) + g.tap_count);
        total = detail::segment_modes_step<kKernels>(g, s, real, pair, st, y, y_old, total);
    }
    return total;
}

}  // namespace pide
