// pide/dot_product.hpp - the one inner loop of the controller (C++17, no libm).
//
//     accumulate_blocks(acc, a, b, q): acc.lane[i mod 8] += a_i b_i,  i < 8q
//     accumulate_two_runs(acc, a, b, q, c, r): accumulate_blocks(acc, a, b, q), then
//                                     accumulate_blocks(acc, a + 8q, c, r)  (a runs on)
//     accumulate_dot(acc, a, b, n):    acc.lane[i mod 8] += a_i b_i,  i < n
//     lanes_total(acc)               = pairwise sum of the 8 lanes
//     dot(a, b, n)                   = lanes_total of one accumulation
//
// Eight independent lanes break the floating-point add dependency chain and
// let the compiler keep them in SIMD registers; several segments accumulate
// into the same lanes and are reduced once. The history rings
// (history_ring.hpp) are padded so that every segment is a whole number of
// blocks and the step never runs a tail; accumulate_dot sends the n mod 8
// tail to distinct lanes, so it adds no serial chain either.
// Cortex-M4F/M7 (float, hard-float ABI): each block is loaded with two vldmia
// (8 coefficients, 8 samples) and accumulated by 8 vfma into lanes 0-3, 12
// instructions per 8 taps (PIDE_DOT_BLOCKS_IN_ASM is then 1). PIDE_PORTABLE_DOT
// disables it. accumulate_two_runs is one block of assembly there: each run's
// loop is entered through a cbz, so it costs 12 (q + r) + 2 instructions plus
// a fixed entry and exit for any split of q + r blocks, none included (the
// instruction count of a ring read does not move with its head,
// history_ring.hpp).
#pragma once

#include <cstddef>

namespace pide {

/// Taps per block of the dot kernel.
inline constexpr std::size_t kDotBlock = 8;

template <class Scalar>
struct DotLanes {
    Scalar lane[kDotBlock] = {Scalar(0), Scalar(0), Scalar(0), Scalar(0), Scalar(0), Scalar(0), Scalar(0), Scalar(0)};
};

template <class Scalar>
inline Scalar lanes_total(const DotLanes<Scalar>& acc) noexcept {
    const Scalar* l = acc.lane;
    return ((l[0] + l[4]) + (l[1] + l[5])) + ((l[2] + l[6]) + (l[3] + l[7]));
}

template <class Scalar>
inline void accumulate_blocks(DotLanes<Scalar>& acc, const Scalar* a, const Scalar* b, std::size_t blocks) noexcept {
    for (; blocks != 0; --blocks, a += kDotBlock, b += kDotBlock)
        for (std::size_t k = 0; k < kDotBlock; ++k) acc.lane[k] += a[k] * b[k];
}

template <class Scalar>
inline void accumulate_two_runs(DotLanes<Scalar>& acc, const Scalar* a, const Scalar* b, std::size_t first_blocks,
                                const Scalar* c, std::size_t second_blocks) noexcept {
    accumulate_blocks(acc, a, b, first_blocks);
    accumulate_blocks(acc, a + first_blocks * kDotBlock, c, second_blocks);
}

#if defined(__arm__) && defined(__thumb2__) && defined(__ARM_FP) && (__ARM_FP & 4) && defined(__ARM_FEATURE_FMA) && \
    !defined(PIDE_PORTABLE_DOT)
#define PIDE_DOT_BLOCKS_IN_ASM 1
// One block: 8 coefficients from a, 8 samples from `samples`, 8 vfma into lanes 0-3; loops to `label`.
#define PIDE_DOT_BLOCK_ASM(samples, count, label) \
    "vldmia %[a]!, {s8-s15}\n\t"                  \
    "vldmia %[" samples                           \
    "]!, {s16-s23}\n\t"                           \
    "vfma.f32 %[s0], s8, s16\n\t"                 \
    "vfma.f32 %[s1], s9, s17\n\t"                 \
    "vfma.f32 %[s2], s10, s18\n\t"                \
    "vfma.f32 %[s3], s11, s19\n\t"                \
    "vfma.f32 %[s0], s12, s20\n\t"                \
    "vfma.f32 %[s1], s13, s21\n\t"                \
    "vfma.f32 %[s2], s14, s22\n\t"                \
    "vfma.f32 %[s3], s15, s23\n\t"                \
    "subs %[" count "], %[" count                 \
    "], #1\n\t"                                   \
    "bne " label "\n\t"
#define PIDE_DOT_LANES_ASM \
    [s0] "+t"(acc.lane[0]), [s1] "+t"(acc.lane[1]), [s2] "+t"(acc.lane[2]), [s3] "+t"(acc.lane[3])
#define PIDE_DOT_CLOBBERS_ASM                                                                                     \
    "s8", "s9", "s10", "s11", "s12", "s13", "s14", "s15", "s16", "s17", "s18", "s19", "s20", "s21", "s22", "s23", \
        "cc", "memory"

inline void accumulate_blocks(DotLanes<float>& acc, const float* a, const float* b, std::size_t blocks) noexcept {
    if (blocks == 0) return;
    __asm volatile("1:\n\t" PIDE_DOT_BLOCK_ASM("b", "blocks", "1b")
                   : [a] "+r"(a), [b] "+r"(b), [blocks] "+r"(blocks), PIDE_DOT_LANES_ASM
                   :
                   : PIDE_DOT_CLOBBERS_ASM);
}

inline void accumulate_two_runs(DotLanes<float>& acc, const float* a, const float* b, std::size_t first_blocks,
                                const float* c, std::size_t second_blocks) noexcept {
    __asm volatile("cbz %[q], 2f\n\t"
                   "1:\n\t" PIDE_DOT_BLOCK_ASM("b", "q", "1b")
                   "2:\n\t"
                   "cbz %[r], 4f\n\t"
                   "3:\n\t" PIDE_DOT_BLOCK_ASM("c", "r", "3b")
                   "4:\n\t"
                   : [a] "+r"(a), [b] "+r"(b), [c] "+r"(c), [q] "+l"(first_blocks), [r] "+l"(second_blocks),
                     PIDE_DOT_LANES_ASM
                   :
                   : PIDE_DOT_CLOBBERS_ASM);
}
#undef PIDE_DOT_BLOCK_ASM
#undef PIDE_DOT_LANES_ASM
#undef PIDE_DOT_CLOBBERS_ASM
#endif

template <class Scalar>
inline void accumulate_dot(DotLanes<Scalar>& acc, const Scalar* a, const Scalar* b, std::size_t n) noexcept {
    const std::size_t blocks = n / kDotBlock;
    accumulate_blocks(acc, a, b, blocks);
    const std::size_t done = blocks * kDotBlock;
    for (std::size_t k = 0; done + k < n; ++k) acc.lane[k] += a[done + k] * b[done + k];
}

template <class Scalar>
inline Scalar dot(const Scalar* a, const Scalar* b, std::size_t n) noexcept {
    DotLanes<Scalar> acc;
    accumulate_dot(acc, a, b, n);
    return lanes_total(acc);
}

}  // namespace pide
