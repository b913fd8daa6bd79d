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
// The sensors read the ring in two runs split at its wrap (copy_jump_corrected);
// the single slots the step reads (the outlet sample's, the windows' ends) are
// selects on the index, not branches.
#pragma once

#include <cstddef>
#include <cstdint>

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

/// One run of copy_jump_corrected (count sensors, h advancing by stride): out[j] =
/// samples[j] - h, or fallback[j] when that is not finite; returns the bad samples.
template <class Scalar>
inline std::uint32_t jump_corrected_run(const Scalar* samples, const Scalar* fallback, Scalar* out, const Scalar* h,
                                        std::size_t stride, std::size_t count) noexcept {
    std::uint32_t bad_count = 0;
    for (std::size_t j = 0; j < count; ++j, h += stride) {
        const Scalar z = samples[j] - *h;  // not finite when x is not (h is finite) or when it overflows
        const std::uint32_t bad = not_finite(z);
        out[j] = select_fallback(bad, z, fallback[j]);
        bad_count += bad;
    }
    return bad_count;
}

#if PIDE_THUMB2_SELECTS
/// Thumb-2 with a single-precision FPU: the exponent test on the core register and the
/// replacement as a conditional move, 14 instructions per sensor at any data.
template <>
inline std::uint32_t jump_corrected_run<float>(const float* samples, const float* fallback, float* out, const float* h,
                                               std::size_t stride, std::size_t count) noexcept {
    std::uint32_t bad_count = 0;
    std::uint32_t bits;
    const std::size_t stride_bytes = stride * sizeof(float);
    __asm__ volatile(
        "cbz %[count], 2f\n\t"
        "1:\n\t"
        "vldmia %[x]!, {s14}\n\t"
        "vldr s15, [%[h]]\n\t"
        "add %[h], %[h], %[stride]\n\t"
        "vsub.f32 s14, s14, s15\n\t"
        "vmov %[bits], s14\n\t"
        "vldmia %[fallback]!, {s15}\n\t"
        "and %[bits], %[bits], #0x7f800000\n\t"
        "cmp %[bits], #0x7f800000\n\t"
        "itt eq\n\t"
        "vmoveq.f32 s14, s15\n\t"
        "addeq %[bad], %[bad], #1\n\t"
        "vstmia %[out]!, {s14}\n\t"
        "subs %[count], %[count], #1\n\t"
        "bne 1b\n\t"
        "2:"
        : [x] "+r"(samples), [fallback] "+r"(fallback), [out] "+r"(out), [h] "+r"(h), [count] "+l"(count),
          [bad] "+r"(bad_count), [bits] "=&r"(bits)
        : [stride] "r"(stride_bytes)
        : "cc", "memory", "s14", "s15");
    return bad_count;
}
#endif

}  // namespace detail

/// out[j] = samples[j] - h at lag j*stride of the jump ring (slots, head) when the sample is
/// good, else fallback[j] (already a mean); returns the count of bad samples. A sample is bad
/// when it is not finite, when its mean would overflow, or, with kCheckRange, when it is
/// outside [lo, hi]. out may be fallback. Lags j*stride < slots for j < n.
///
/// The sensors are read in two runs, [0, first) and [first, n), each with a pointer that
/// advances by stride: the wrap of the ring falls between them when it falls among the
/// sensors, and first is then the count before it; otherwise first = n - 1. Both runs are
/// the same loop (the outer loop over them is not unrolled) and neither is empty (n >= 2),
/// so the step's instruction count does not move with the head.
template <bool kCheckRange, class Scalar>
inline std::uint32_t copy_jump_corrected(const Scalar* __restrict samples, const Scalar* fallback, Scalar* out,
                                         std::size_t n, const Scalar* jumps, std::size_t head, std::size_t slots,
                                         std::size_t stride, Scalar lo, Scalar hi) noexcept {
    const std::size_t before_wrap = (slots - head + stride - 1) / stride;
    const std::size_t last_split = n < 2 ? n : n - 1;
    const std::size_t first = before_wrap < last_split ? before_wrap : last_split;
    const std::size_t second = head + first * stride;
    const Scalar* const run_jumps[2] = {jumps + head, jumps + (second - slots * (second >= slots))};
    const std::size_t run_end[2] = {first, n};
    std::uint32_t bad_count = 0;
    std::size_t j = 0;
    const std::size_t runs = opaque(std::size_t{2});  // a loop of two trips, not two copies
    for (std::size_t run = 0; run < runs; ++run) {
        const Scalar* h = run_jumps[run];
        if constexpr (!kCheckRange) {
            bad_count += detail::jump_corrected_run(samples + j, fallback + j, out + j, h, stride, run_end[run] - j);
            j = run_end[run];
        } else {
            for (; j < run_end[run]; ++j, h += stride) {
                const Scalar x = samples[j];
                const Scalar z = x - *h;  // not finite when x is not (h is finite) or when it overflows
                const std::uint32_t bad = not_finite(z) | out_of_range(x, lo, hi);
                out[j] = select_fallback(bad, z, fallback[j]);
                bad_count += bad;
            }
        }
    }
    return bad_count;
}

}  // namespace pide
