// pide/exponential_mode_kernels.hpp - one mode's step of the block recursion
// (pide/exponential_history.hpp) in Thumb-2 assembly for a single-precision
// FPv4 FPU (Cortex-M4F), float only. Included by exponential_history.hpp;
// PIDE_EXPONENTIAL_MODES_IN_ASM is 1 where these kernels replace the portable
// real_mode_step/pair_mode_step (PIDE_PORTABLE_EXPONENTIAL disables them).
//
// Each kernel performs the portable step's operations in its order and with
// its roundings (products and sums rounded one by one, a fused multiply-add
// exactly where the portable code calls fused_multiply_add), so that its
// results are bit-identical to the portable code compiled without
// floating-point contraction (the host's code); a target test checks that
// (tests/firmware/exponential_kernels_target.cpp). What it saves is the
// compiler's shape of the same work: one vldmia for a mode's constants and one
// for its state words, the selects as conditional register moves in IT blocks
// (the same instructions whether taken or not, and a move, not a
// multiplication, so an inf is dropped as exactly as by an integer mask).
//
// Operands: the mode's constants (RealMode: z, z^B, z^W, z^e, z^(e+B), a,
// z^B's low word; PairMode in the order its Phase A and Phase B read them:
// z, z^B, z^B low, z^e, z^(e+B), then z^W, 2a), its state words (layout of
// exponential_history.hpp), the byte offsets from the state of the Q slots
// written (current block), read by Horner and read by the rebuild, the 0/1
// flags start, horner, rebuild, the samples y and y_old, and the running total
// H. Registers s3-s31 are clobbered (the compiler saves s16-s31 once per call
// of the enclosing function).
#pragma once

#include <cstdint>

#if defined(__arm__) && defined(__thumb2__) && defined(__ARM_FP) && (__ARM_FP & 4) && defined(__ARM_FEATURE_FMA) && \
    !defined(PIDE_PORTABLE_EXPONENTIAL)
#define PIDE_EXPONENTIAL_MODES_IN_ASM 1
#else
#define PIDE_EXPONENTIAL_MODES_IN_ASM 0
#endif

#if PIDE_EXPONENTIAL_MODES_IN_ASM
namespace pide::detail {

/// The 0/1 flags and Q-slot byte offsets of a segment's step, as the kernels read them.
struct ModeKernelStep {
    std::uint32_t start, horner, rebuild;
    std::uint32_t slot_offset, term_offset, previous_offset;
};

inline constexpr std::uint32_t kFloatOneBits = 0x3F800000u;

/// A real mode: constants at m (7 words), state at st; total += Re(a S).
inline void real_mode_kernel(const float* m, float* st, const ModeKernelStep& s, float y, float y_old,
                             float& total) noexcept {
    std::uint32_t address;
    __asm__ volatile(
        "vldmia %[m], {s16-s22}\n\t"  // z zB zW ze zeB a zBlow
        "vldmia %[st], {s8-s14}\n\t"  // Sr P R Rl Z D Zl
        "add %[address], %[st], %[term_offset]\n\t"
        "vldr s24, [%[address]]\n\t"
        "add %[address], %[st], %[previous_offset]\n\t"
        "vldr s23, [%[address]]\n\t"
        "cmp %[horner], #0\n\t"
        "it eq\n\t"
        "vmoveq s24, %[zero]\n\t"  // term
        "vmul.f32 s25, s22, s10\n\t"
        "vadd.f32 s25, s25, s24\n\t"
        "vmul.f32 s26, s17, s10\n\t"
        "vadd.f32 s26, s26, s25\n\t"  // zB R + (zBlow R + term)
        "cmp %[start], #0\n\t"
        "ittt ne\n\t"
        "vmovne s9, %[zero]\n\t"   // P kept: 0 at a block start
        "vmovne.f32 s11, s10\n\t"  // R latched
        "vmovne.f32 s26, s24\n\t"  // R restarts with the term
        "vmov.f32 s10, s26\n\t"
        "vmov.f32 s15, %[y]\n\t"
        "vfma.f32 s15, s16, s9\n\t"
        "vmov.f32 s9, s15\n\t"  // P = z P + y
        "add %[address], %[st], %[slot_offset]\n\t"
        "vstr s9, [%[address]]\n\t"
        "vmul.f32 s27, s19, s23\n\t"
        "vadd.f32 s27, s9, s27\n\t"
        "vmul.f32 s28, s20, s11\n\t"
        "vadd.f32 s27, s27, s28\n\t"  // rebuilt S_r
        "vmul.f32 s28, s16, s12\n\t"  // next = z Z
        "vneg.f32 s29, s28\n\t"
        "vfma.f32 s29, s16, s12\n\t"
        "vfma.f32 s29, s16, s14\n\t"  // Z_low
        "vmul.f32 s30, s18, %[y_old]\n\t"
        "vsub.f32 s30, %[y], s30\n\t"
        "vmul.f32 s31, s16, s13\n\t"
        "vadd.f32 s13, s31, s30\n\t"  // D
        "vmov.f32 s12, s28\n\t"
        "vmov.f32 s14, s29\n\t"
        "cmp %[rebuild], #0\n\t"
        "itttt ne\n\t"
        "vmovne.f32 s8, s27\n\t"
        "vmovne s12, %[one]\n\t"
        "vmovne s14, %[zero]\n\t"
        "vmovne s13, %[zero]\n\t"
        "vmul.f32 s30, s14, s8\n\t"
        "vadd.f32 s30, s30, s13\n\t"
        "vmul.f32 s31, s12, s8\n\t"
        "vadd.f32 s30, s31, s30\n\t"
        "vmul.f32 s30, s21, s30\n\t"
        "vadd.f32 %[total], %[total], s30\n\t"
        "vstmia %[st], {s8-s14}"
        : [total] "+t"(total), [address] "=&r"(address)
        : [m] "r"(m), [st] "r"(st), [term_offset] "r"(s.term_offset), [previous_offset] "r"(s.previous_offset),
          [slot_offset] "r"(s.slot_offset), [start] "r"(s.start), [horner] "r"(s.horner), [rebuild] "r"(s.rebuild),
          [zero] "r"(0u), [one] "r"(kFloatOneBits), [y] "t"(y), [y_old] "t"(y_old)
        : "cc", "memory", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "s12", "s13", "s14", "s15", "s16",
          "s17", "s18", "s19", "s20", "s21", "s22", "s23", "s24", "s25", "s26", "s27", "s28", "s29", "s30", "s31");
}

/// Phase A of a complex pair: Horner, the block start, P, the Q slot and the rebuild of S_r.
/// Constants z zB zBlow ze zeB at m (10 words), state words 0..7 (Sr P R Rl); leaves S_r in s8, s9.
#define PIDE_PAIR_PHASE_A                                                                   \
    "vldmia %[m], {s16-s25}\n\t" /* z s16,17 zB s18,19 zBlow s20,21 ze s22,23 zeB s24,25 */ \
    "vldmia %[st], {s8-s15}\n\t" /* Sr s8,9 P s10,11 R s12,13 Rl s14,15 */                  \
    "add %[address], %[st], %[term_offset]\n\t"                                             \
    "vldmia %[address], {s26-s27}\n\t"                                                      \
    "add %[address], %[st], %[previous_offset]\n\t"                                         \
    "vldmia %[address], {s28-s29}\n\t"                                                      \
    "vmul.f32 s3, s18, s12\n\t"                                                             \
    "vmul.f32 s4, s19, s13\n\t"                                                             \
    "vsub.f32 s3, s3, s4\n\t"                                                               \
    "vmul.f32 s4, s18, s13\n\t"                                                             \
    "vmul.f32 s5, s19, s12\n\t"                                                             \
    "vadd.f32 s4, s4, s5\n\t" /* zB R */                                                    \
    "vmul.f32 s5, s20, s12\n\t"                                                             \
    "vmul.f32 s6, s21, s13\n\t"                                                             \
    "vsub.f32 s5, s5, s6\n\t"                                                               \
    "vmul.f32 s6, s20, s13\n\t"                                                             \
    "vmul.f32 s7, s21, s12\n\t"                                                             \
    "vadd.f32 s6, s6, s7\n\t" /* zBlow R */                                                 \
    "cmp %[horner], #0\n\t"                                                                 \
    "itt eq\n\t"                                                                            \
    "vmoveq s26, %[zero]\n\t"                                                               \
    "vmoveq s27, %[zero]\n\t" /* term */                                                    \
    "vadd.f32 s5, s5, s26\n\t"                                                              \
    "vadd.f32 s6, s6, s27\n\t"                                                              \
    "vadd.f32 s30, s3, s5\n\t"                                                              \
    "vadd.f32 s31, s4, s6\n\t" /* zB R + (zBlow R + term) */                                \
    "cmp %[start], #0\n\t"                                                                  \
    "itttt ne\n\t"                                                                          \
    "vmovne s10, %[zero]\n\t"                                                               \
    "vmovne s11, %[zero]\n\t" /* P kept: 0 at a block start */                              \
    "vmovne.f32 s14, s12\n\t"                                                               \
    "vmovne.f32 s15, s13\n\t" /* R latched */                                               \
    "itt ne\n\t"                                                                            \
    "vmovne.f32 s30, s26\n\t"                                                               \
    "vmovne.f32 s31, s27\n\t" /* R restarts with the term */                                \
    "vmov.f32 s12, s30\n\t"                                                                 \
    "vmov.f32 s13, s31\n\t"                                                                 \
    "vmov.f32 s3, %[y]\n\t"                                                                 \
    "vfms.f32 s3, s17, s11\n\t"                                                             \
    "vfma.f32 s3, s16, s10\n\t"                                                             \
    "vmul.f32 s4, s17, s10\n\t"                                                             \
    "vfma.f32 s4, s16, s11\n\t"                                                             \
    "vmov.f32 s10, s3\n\t"                                                                  \
    "vmov.f32 s11, s4\n\t" /* P = z P + y */                                                \
    "add %[address], %[st], %[slot_offset]\n\t"                                             \
    "vstmia %[address], {s10-s11}\n\t"                                                      \
    "vmul.f32 s3, s22, s28\n\t"                                                             \
    "vmul.f32 s4, s23, s29\n\t"                                                             \
    "vsub.f32 s3, s3, s4\n\t"                                                               \
    "vmul.f32 s4, s22, s29\n\t"                                                             \
    "vmul.f32 s5, s23, s28\n\t"                                                             \
    "vadd.f32 s4, s4, s5\n\t" /* ze Q_prev */                                               \
    "vmul.f32 s5, s24, s14\n\t"                                                             \
    "vmul.f32 s6, s25, s15\n\t"                                                             \
    "vsub.f32 s5, s5, s6\n\t"                                                               \
    "vmul.f32 s6, s24, s15\n\t"                                                             \
    "vmul.f32 s7, s25, s14\n\t"                                                             \
    "vadd.f32 s6, s6, s7\n\t" /* zeB R_latched */                                           \
    "vadd.f32 s3, s3, s5\n\t"                                                               \
    "vadd.f32 s4, s4, s6\n\t"                                                               \
    "vadd.f32 s3, s10, s3\n\t"                                                              \
    "vadd.f32 s4, s11, s4\n\t" /* rebuilt S_r */                                            \
    "cmp %[rebuild], #0\n\t"                                                                \
    "itt ne\n\t"                                                                            \
    "vmovne.f32 s8, s3\n\t"                                                                 \
    "vmovne.f32 s9, s4\n\t"                                                                 \
    "vstmia %[st], {s8-s15}\n\t"

/// Phase B: the power Z (with its low word), the slide D and the output. Constants zW s18,19 and
/// 2a s20,21 at m + 40 bytes, state words 8..13 (Z D Zl); z in s16,17 and S_r in s8,9 from phase A.
#define PIDE_PAIR_PHASE_B                                                \
    "add %[address], %[m], #40\n\t"                                      \
    "vldmia %[address], {s18-s21}\n\t"                                   \
    "add %[address], %[st], #32\n\t"                                     \
    "vldmia %[address], {s22-s27}\n\t" /* Z s22,23 D s24,25 Zl s26,27 */ \
    "vmul.f32 s5, s17, s23\n\t"        /* t = Im z Im Z */               \
    "vmul.f32 s6, s17, s22\n\t"        /* u = Im z Re Z */               \
    "vmul.f32 s10, s16, s22\n\t"                                         \
    "vsub.f32 s10, s10, s5\n\t"                                          \
    "vmul.f32 s11, s16, s23\n\t"                                         \
    "vadd.f32 s11, s11, s6\n\t" /* next = z Z */                         \
    "vneg.f32 s3, s10\n\t"                                               \
    "vfma.f32 s3, s16, s22\n\t"                                          \
    "vsub.f32 s3, s3, s5\n\t"                                            \
    "vneg.f32 s4, s5\n\t"                                                \
    "vfma.f32 s4, s17, s23\n\t"                                          \
    "vsub.f32 s3, s3, s4\n\t"                                            \
    "vneg.f32 s4, s11\n\t"                                               \
    "vfma.f32 s4, s16, s23\n\t"                                          \
    "vadd.f32 s4, s4, s6\n\t"                                            \
    "vneg.f32 s7, s6\n\t"                                                \
    "vfma.f32 s7, s17, s22\n\t"                                          \
    "vadd.f32 s4, s4, s7\n\t" /* the rounding of next */                 \
    "vmul.f32 s14, s16, s26\n\t"                                         \
    "vmul.f32 s7, s17, s27\n\t"                                          \
    "vsub.f32 s14, s14, s7\n\t"                                          \
    "vmul.f32 s15, s16, s27\n\t"                                         \
    "vmul.f32 s7, s17, s26\n\t"                                          \
    "vadd.f32 s15, s15, s7\n\t"                                          \
    "vadd.f32 s14, s14, s3\n\t"                                          \
    "vadd.f32 s15, s15, s4\n\t" /* Z_low */                              \
    "vmul.f32 s12, s16, s24\n\t"                                         \
    "vmul.f32 s7, s17, s25\n\t"                                          \
    "vsub.f32 s12, s12, s7\n\t"                                          \
    "vmul.f32 s13, s16, s25\n\t"                                         \
    "vmul.f32 s7, s17, s24\n\t"                                          \
    "vadd.f32 s13, s13, s7\n\t"                                          \
    "vmul.f32 s7, s18, %[y_old]\n\t"                                     \
    "vsub.f32 s7, %[y], s7\n\t"                                          \
    "vadd.f32 s12, s12, s7\n\t"                                          \
    "vmul.f32 s7, s19, %[y_old]\n\t"                                     \
    "vsub.f32 s13, s13, s7\n\t" /* D */                                  \
    "cmp %[rebuild], #0\n\t"                                             \
    "itttt ne\n\t"                                                       \
    "vmovne s10, %[one]\n\t"                                             \
    "vmovne s11, %[zero]\n\t"                                            \
    "vmovne s12, %[zero]\n\t"                                            \
    "vmovne s13, %[zero]\n\t"                                            \
    "itt ne\n\t"                                                         \
    "vmovne s14, %[zero]\n\t"                                            \
    "vmovne s15, %[zero]\n\t"                                            \
    "vstmia %[address], {s10-s15}\n\t"                                   \
    "vmul.f32 s3, s10, s8\n\t"                                           \
    "vmul.f32 s4, s11, s9\n\t"                                           \
    "vsub.f32 s3, s3, s4\n\t"                                            \
    "vmul.f32 s4, s10, s9\n\t"                                           \
    "vmul.f32 s5, s11, s8\n\t"                                           \
    "vadd.f32 s4, s4, s5\n\t" /* Z S_r */                                \
    "vmul.f32 s5, s14, s8\n\t"                                           \
    "vmul.f32 s6, s15, s9\n\t"                                           \
    "vsub.f32 s5, s5, s6\n\t"                                            \
    "vmul.f32 s6, s14, s9\n\t"                                           \
    "vmul.f32 s7, s15, s8\n\t"                                           \
    "vadd.f32 s6, s6, s7\n\t" /* Z_low S_r */                            \
    "vadd.f32 s5, s5, s12\n\t"                                           \
    "vadd.f32 s6, s6, s13\n\t"                                           \
    "vadd.f32 s3, s3, s5\n\t"                                            \
    "vadd.f32 s4, s4, s6\n\t" /* S */                                    \
    "vmul.f32 s5, s20, s3\n\t"                                           \
    "vmul.f32 s6, s21, s4\n\t"                                           \
    "vsub.f32 s5, s5, s6\n\t"                                            \
    "vadd.f32 %[total], %[total], s5"

/// A complex pair: constants at m (14 words), state at st; total += 2 Re(a S) (the stored residue is 2a).
inline void pair_mode_kernel(const float* m, float* st, const ModeKernelStep& s, float y, float y_old,
                             float& total) noexcept {
    std::uint32_t address;
    __asm__ volatile(
        PIDE_PAIR_PHASE_A PIDE_PAIR_PHASE_B
        : [total] "+t"(total), [address] "=&r"(address)
        : [m] "r"(m), [st] "r"(st), [term_offset] "r"(s.term_offset), [previous_offset] "r"(s.previous_offset),
          [slot_offset] "r"(s.slot_offset), [start] "r"(s.start), [horner] "r"(s.horner), [rebuild] "r"(s.rebuild),
          [zero] "r"(0u), [one] "r"(kFloatOneBits), [y] "t"(y), [y_old] "t"(y_old)
        : "cc", "memory", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "s12", "s13", "s14", "s15", "s16",
          "s17", "s18", "s19", "s20", "s21", "s22", "s23", "s24", "s25", "s26", "s27", "s28", "s29", "s30", "s31");
}

#undef PIDE_PAIR_PHASE_A
#undef PIDE_PAIR_PHASE_B

}  // namespace pide::detail
#endif
