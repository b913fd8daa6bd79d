// pide/jump_history.hpp - the held input's jumps where they meet the samples
// (hold_midpoint; docs/numerics.md section 8).
//
// With D1 = N T and the sensor spacing dy = q T, the step the hold makes at
// t_m enters the plant at t_m + D1 and passes sensor j (y_j = j dy) exactly at
// the sampling instant t_m + D1 + j q T; the right-continuous hold makes that
// sample read the newer side. The law weighs the mean of the two sides,
//
//     z_j(t_k) = u(y_j, t_k) - h_{k - j q},      h_m = (U_{m-N} - U_{m-N-1}) / 2,
//
// h_m being the half jump that entered the inlet at t_m. The outlet sample is
// sensor M-1 (lag (M-1) q = 1/T). The ring keeps h over lags 0..J-1,
// J = (1 + D2)/T + R, so that the outlet samples at lags D2/T .. D2/T + R - 1
// (the end of the law's outlet history and of the reconstruction's source
// windows) can be read on their one-sided values, z +- h at jump lags
// (1 + D2)/T + m (the header's jump_correction weighs them).
//
//     jump_history [J + 7]     ring of history_ring.hpp: lag l holds h_{k-l}
//
// The sensors read the ring in runs split where they pass its wrap, one by one
// in two runs or, on Thumb-2 with a single-precision FPU, in pairs in three
// runs (copy_jump_corrected); the single slots the step reads (the outlet
// sample's, the windows' ends) are selects on the index, not branches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "pide/finite.hpp"

namespace pide {

/// (head + lag) mod slots, for lag < slots.
constexpr std::size_t jump_slot(std::size_t head, std::size_t lag, std::size_t slots) noexcept {
    const std::size_t unwrapped = head + lag;
    return unwrapped >= slots ? unwrapped - slots : unwrapped;
}

/// (newer - older)/2, as two halves (no overflow for finite inputs).
template <class Scalar>
inline Scalar half_difference(Scalar newer, Scalar older) noexcept {
    return Scalar(0.5) * newer - Scalar(0.5) * older;
}

/// sample - half_jump, or the sample where that overflows (a stored value stays finite).
template <class Scalar>
inline Scalar jump_corrected(Scalar sample, Scalar half_jump) noexcept {
    const Scalar z = sample - half_jump;
    return select_fallback(not_finite(z), z, sample);
}

namespace detail {

/// One sensor of copy_jump_corrected: out = sample - h, or fallback when the sample is bad;
/// returns 1 for a bad sample.
template <bool kCheckRange, class Scalar>
inline std::uint32_t jump_corrected_one(Scalar sample, Scalar fallback, Scalar h, Scalar& out, Scalar lo,
                                        Scalar hi) noexcept {
    const Scalar z = sample - h;  // not finite when the sample is not (h is finite) or when it overflows
    std::uint32_t bad = not_finite(z);
    if constexpr (kCheckRange) bad |= out_of_range(sample, lo, hi);
    out = select_fallback(bad, z, fallback);
    return bad;
}

/// One run of copy_jump_corrected_in_runs: count sensors, h advancing by stride. Returns the bad
/// samples.
template <bool kCheckRange, class Scalar>
inline std::uint32_t jump_corrected_run(const Scalar* samples, const Scalar* fallback, Scalar* out, const Scalar* h,
                                        std::size_t stride, std::size_t count, Scalar lo, Scalar hi) noexcept {
    std::uint32_t bad_count = 0;
    for (std::size_t j = 0; j < count; ++j, h += stride)
        bad_count += jump_corrected_one<kCheckRange>(samples[j], fallback[j], *h, out[j], lo, hi);
    return bad_count;
}

/// copy_jump_corrected in two runs, [0, first) and [first, n), each with a pointer that
/// advances by stride: the wrap of the ring falls between them when it falls among the sensors,
/// and first is then the count before it; otherwise first = n - 1. Both runs are the same loop
/// (the outer loop over them is not unrolled) and neither is empty (n >= 2), so the instruction
/// count does not move with the head.
template <bool kCheckRange, class Scalar>
inline std::uint32_t copy_jump_corrected_in_runs(const Scalar* __restrict samples, const Scalar* fallback, Scalar* out,
                                                 std::size_t n, const Scalar* jumps, std::size_t head,
                                                 std::size_t slots, std::size_t stride, Scalar lo, Scalar hi) noexcept {
    const std::size_t before_wrap = (slots - head + stride - 1) / stride;
    const std::size_t last_split = n < 2 ? n : n - 1;
    const std::size_t first = before_wrap < last_split ? before_wrap : last_split;
    const std::size_t second = head + first * stride;
    const Scalar* const run_jumps[2] = {jumps + head, jumps + (second - slots * (second >= slots))};
    const std::size_t run_start[2] = {0, first};
    const std::size_t run_end[2] = {first, n};
    std::uint32_t bad_count = 0;
    const std::size_t runs = opaque(std::size_t{2});  // a loop of two trips, not two copies
    for (std::size_t run = 0; run < runs; ++run) {
        const std::size_t j = run_start[run];
        bad_count += jump_corrected_run<kCheckRange>(samples + j, fallback + j, out + j, run_jumps[run], stride,
                                                     run_end[run] - j, lo, hi);
    }
    return bad_count;
}

/// Runs of copy_jump_corrected_in_pairs.
inline constexpr std::size_t kJumpPairRuns = 3;

/// A run of copy_jump_corrected_in_pairs: its pairs, and the half jumps of its first pair's
/// even and odd sensor.
template <class Scalar>
struct JumpPairRun {
    std::size_t pairs;
    const Scalar* even_h;
    const Scalar* odd_h;
};

/// The pairs of sensors 2i, 2i + 1 of kJumpPairRuns runs, one after the other, the half jumps'
/// pointers of a run advancing by 2 stride; samples, fallback and out advance past them.
/// Returns the bad samples.
template <bool kCheckRange, class Scalar>
inline std::uint32_t jump_corrected_pair_runs(const Scalar*& samples, const Scalar*& fallback, Scalar*& out,
                                              const JumpPairRun<Scalar>* runs, std::size_t stride, Scalar lo,
                                              Scalar hi) noexcept {
    std::uint32_t bad_count = 0;
    for (std::size_t r = 0; r < kJumpPairRuns; ++r) {
        const Scalar* even_h = runs[r].even_h;
        const Scalar* odd_h = runs[r].odd_h;
        for (std::size_t i = 0; i < runs[r].pairs;
             ++i, samples += 2, fallback += 2, out += 2, even_h += 2 * stride, odd_h += 2 * stride) {
            const Scalar first_fallback = fallback[0], second_fallback = fallback[1];  // out may be fallback
            bad_count += jump_corrected_one<kCheckRange>(samples[0], first_fallback, *even_h, out[0], lo, hi);
            bad_count += jump_corrected_one<kCheckRange>(samples[1], second_fallback, *odd_h, out[1], lo, hi);
        }
    }
    return bad_count;
}

#if PIDE_THUMB2_SELECTS
/// Thumb-2 with a single-precision FPU, no range check: one loop of assembly over the runs and
/// their pairs; the two samples, fallbacks and outputs each moved by one vldmia/vstmia, both
/// exponents moved by one vmov, the replacements as conditional moves; 22 instructions per pair
/// and 7 per run at any data. (An empty run's taken cbz makes the cycles, not the instructions,
/// differ by a few between heads.)
template <>
inline std::uint32_t jump_corrected_pair_runs<false, float>(const float*& samples, const float*& fallback, float*& out,
                                                            const JumpPairRun<float>* runs, std::size_t stride, float,
                                                            float) noexcept {
    static_assert(sizeof(JumpPairRun<float>) == 12, "three words per run");
    // The runs still to go count down in the top bits of the bad samples' count (fewer than
    // 2^28 sensors), which frees a register: the asm compiles at -O0 as well.
    static_assert(kJumpPairRuns < 16, "the runs' count in the top 4 bits");
    std::uint32_t bad_and_runs = static_cast<std::uint32_t>(kJumpPairRuns) << 28;
    std::uint32_t even_bits, odd_bits, pairs;
    const float* even_h;
    const float* odd_h;
    const std::size_t step_bytes = 2 * stride * sizeof(float);
    __asm__ volatile(
        "0:\n\t"
        "ldr %[pairs], [%[runs]], #4\n\t"
        "ldr %[even_h], [%[runs]], #4\n\t"
        "ldr %[odd_h], [%[runs]], #4\n\t"
        "cbz %[pairs], 2f\n\t"
        "1:\n\t"
        "vldmia %[x]!, {s12-s13}\n\t"
        "vldr s14, [%[even_h]]\n\t"
        "vldr s15, [%[odd_h]]\n\t"
        "add %[even_h], %[even_h], %[step]\n\t"
        "add %[odd_h], %[odd_h], %[step]\n\t"
        "vsub.f32 s12, s12, s14\n\t"
        "vsub.f32 s13, s13, s15\n\t"
        "vldmia %[fallback]!, {s14-s15}\n\t"
        "vmov %[even_bits], %[odd_bits], s12, s13\n\t"
        "and %[even_bits], %[even_bits], #0x7f800000\n\t"
        "and %[odd_bits], %[odd_bits], #0x7f800000\n\t"
        "cmp %[even_bits], #0x7f800000\n\t"
        "itt eq\n\t"
        "vmoveq.f32 s12, s14\n\t"
        "addeq %[bad], %[bad], #1\n\t"
        "cmp %[odd_bits], #0x7f800000\n\t"
        "itt eq\n\t"
        "vmoveq.f32 s13, s15\n\t"
        "addeq %[bad], %[bad], #1\n\t"
        "vstmia %[out]!, {s12-s13}\n\t"
        "subs %[pairs], %[pairs], #1\n\t"
        "bne 1b\n\t"
        "2:\n\t"
        "sub %[bad], %[bad], #0x10000000\n\t"
        "cmp %[bad], #0x10000000\n\t"
        "bhs 0b"
        : [x] "+r"(samples), [fallback] "+r"(fallback), [out] "+r"(out), [runs] "+r"(runs), [pairs] "=&l"(pairs),
          [even_h] "=&r"(even_h), [odd_h] "=&r"(odd_h), [bad] "+r"(bad_and_runs), [even_bits] "=&r"(even_bits),
          [odd_bits] "=&r"(odd_bits)
        : [step] "r"(step_bytes)
        : "cc", "memory", "s12", "s13", "s14", "s15");
    return bad_and_runs;  // the runs' count is down to 0
}
#endif

/// copy_jump_corrected in pairs: the sensors go in pairs (2i, 2i + 1), the even ones' half jumps
/// read through one pointer and the odd ones' through another, each advancing by 2 stride; a
/// pointer is moved back by the ring's length at the pair where its sensors pass the wrap. The
/// odd pointer passes it first, at pair floor(w/2), the even one at ceil(w/2) (w: sensors before
/// the wrap), so the pairs go in three runs, the middle one of 0 or 1 pairs; with n odd the last
/// sensor follows on its own. The runs are one loop and their lengths add up to n/2, so the
/// step's instruction count does not move with the head.
template <bool kCheckRange, class Scalar>
inline std::uint32_t copy_jump_corrected_in_pairs(const Scalar* __restrict samples, const Scalar* fallback, Scalar* out,
                                                  std::size_t n, const Scalar* jumps, std::size_t head,
                                                  std::size_t slots, std::size_t stride, Scalar lo,
                                                  Scalar hi) noexcept {
    if (n == 0) return 0;
    const std::size_t pairs = n / 2;
    const std::size_t before_wrap = (slots - head + stride - 1) / stride;
    const std::size_t odd_wrap = before_wrap / 2 < pairs ? before_wrap / 2 : pairs;
    const std::size_t even_wrap = (before_wrap + 1) / 2 < pairs ? (before_wrap + 1) / 2 : pairs;
    const std::size_t last = n - 1;
    const auto jump_at = [&](std::size_t sensor) {
        const std::size_t j = sensor < last ? sensor : last;
        const std::size_t unwrapped = head + j * stride;
        return jumps + (unwrapped - slots * static_cast<std::size_t>(unwrapped >= slots));
    };
    const JumpPairRun<Scalar> runs[kJumpPairRuns] = {
        {odd_wrap, jump_at(0), jump_at(1)},
        {even_wrap - odd_wrap, jump_at(2 * odd_wrap), jump_at(2 * odd_wrap + 1)},
        {pairs - even_wrap, jump_at(2 * even_wrap), jump_at(2 * even_wrap + 1)}};
    const Scalar* x = samples;
    const Scalar* kept = fallback;
    Scalar* row = out;
    std::uint32_t bad_count = jump_corrected_pair_runs<kCheckRange>(x, kept, row, runs, stride, lo, hi);
    if (n % 2 != 0) bad_count += jump_corrected_one<kCheckRange>(*x, *kept, *jump_at(last), *row, lo, hi);
    return bad_count;
}

}  // namespace detail

/// out[j] = samples[j] - h at lag j*stride of the jump ring (slots, head) when the sample is
/// good, else fallback[j] (already a mean); returns the count of bad samples. A sample is bad
/// when it is not finite, when its mean would overflow, or, with kCheckRange, when it is
/// outside [lo, hi]. out may be fallback. Lags j*stride < slots for j < n. On Thumb-2 with a
/// single-precision FPU (float, no range check) the sensors go in pairs of assembly
/// (copy_jump_corrected_in_pairs), elsewhere one by one in two runs
/// (copy_jump_corrected_in_runs, the faster shape for a compiler that pipelines the loop).
template <bool kCheckRange, class Scalar>
inline std::uint32_t copy_jump_corrected(const Scalar* __restrict samples, const Scalar* fallback, Scalar* out,
                                         std::size_t n, const Scalar* jumps, std::size_t head, std::size_t slots,
                                         std::size_t stride, Scalar lo, Scalar hi) noexcept {
#if PIDE_THUMB2_SELECTS
    if constexpr (std::is_same_v<Scalar, float> && !kCheckRange)
        return detail::copy_jump_corrected_in_pairs<kCheckRange>(samples, fallback, out, n, jumps, head, slots, stride,
                                                                 lo, hi);
#endif
    return detail::copy_jump_corrected_in_runs<kCheckRange>(samples, fallback, out, n, jumps, head, slots, stride, lo,
                                                            hi);
}

}  // namespace pide
