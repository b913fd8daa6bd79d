// pide/dot_product.hpp - the one inner loop of the controller (C++17, no libm).
//
//     dot(a, b, n) = sum_{i<n} a_i b_i
//
// Portable version: eight independent accumulators (lanes, summed pairwise at
// the end) break the floating-point add dependency chain and let the compiler
// keep them in two SIMD registers; the n mod 8 tail follows the body.
// Cortex-M4F/M7 (float, hard-float ABI): blocks of 8 taps, each loaded with
// two vldmia (8 coefficients, 8 samples) and accumulated by 8 vfma into four
// accumulators, 12 instructions per 8 taps; the n mod 8 tail is portable.
// Define PIDE_PORTABLE_DOT to use the portable loop everywhere.
#pragma once

#include <cstddef>

namespace pide {

template <class Scalar>
inline Scalar dot(const Scalar* a, const Scalar* b, std::size_t n) noexcept {
    Scalar lane[8] = {Scalar(0), Scalar(0), Scalar(0), Scalar(0), Scalar(0), Scalar(0), Scalar(0), Scalar(0)};
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8)
        for (std::size_t k = 0; k < 8; ++k) lane[k] += a[i + k] * b[i + k];
    for (; i < n; ++i) lane[0] += a[i] * b[i];
    return ((lane[0] + lane[4]) + (lane[1] + lane[5])) + ((lane[2] + lane[6]) + (lane[3] + lane[7]));
}

#if defined(__arm__) && defined(__ARM_FP) && (__ARM_FP & 4) && defined(__ARM_FEATURE_FMA) && \
    !defined(PIDE_PORTABLE_DOT)
inline float dot(const float* a, const float* b, std::size_t n) noexcept {
    float s0 = 0.0f, s1 = 0.0f, s2 = 0.0f, s3 = 0.0f;
    std::size_t blocks = n / 8;
    if (blocks != 0) {
        __asm volatile(
            "1:\n\t"
            "vldmia %[a]!, {s8-s15}\n\t"
            "vldmia %[b]!, {s16-s23}\n\t"
            "vfma.f32 %[s0], s8, s16\n\t"
            "vfma.f32 %[s1], s9, s17\n\t"
            "vfma.f32 %[s2], s10, s18\n\t"
            "vfma.f32 %[s3], s11, s19\n\t"
            "vfma.f32 %[s0], s12, s20\n\t"
            "vfma.f32 %[s1], s13, s21\n\t"
            "vfma.f32 %[s2], s14, s22\n\t"
            "vfma.f32 %[s3], s15, s23\n\t"
            "subs %[blocks], %[blocks], #1\n\t"
            "bne 1b"
            : [a] "+r"(a), [b] "+r"(b), [blocks] "+r"(blocks), [s0] "+t"(s0), [s1] "+t"(s1), [s2] "+t"(s2),
              [s3] "+t"(s3)
            :
            : "s8", "s9", "s10", "s11", "s12", "s13", "s14", "s15", "s16", "s17", "s18", "s19", "s20", "s21",
              "s22", "s23", "cc", "memory");
    }
    for (std::size_t i = 0; i < n % 8; ++i) s0 += a[i] * b[i];
    return (s0 + s1) + (s2 + s3);
}
#endif

}  // namespace pide
