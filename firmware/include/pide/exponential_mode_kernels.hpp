// pide/exponential_mode_kernels.hpp - one mode's step of the block recursion
// (pide/exponential_history.hpp) in Thumb-2 assembly for a single-precision
// FPv4 FPU (Cortex-M4F), float only. Included by exponential_history.hpp;
// PIDE_EXPONENTIAL_MODES_IN_ASM is 1 where these kernels replace the portable
// real_mode_step/pair_mode_step (PIDE_PORTABLE_EXPONENTIAL, or PIDE_PORTABLE_SELECT, disables them).
//
// Each kernel performs the portable step's operations in its order and with
// its roundings (a fused multiply-add exactly where the portable code calls
// fused_multiply_add, every other product and sum rounded on its own), so its
// results are bit-identical to the portable code's with a hardware fused
// multiply-add (on a host without one, the portable code's products in double
// may differ in the last bit at float halfway points); a target test
// checks that against the portable steps compiled without floating-point
// contraction (firmware/target/exponential_kernels_check.cpp). What it saves
// is the compiler's shape of the same work: one vldmia for a mode's constants
// and one for its state words, the block position's three flags loaded into
// the APSR once per mode (N: block start, Z: rebuild, C: Horner term), and the
// selects as conditional register moves in IT blocks (the same instructions
// whether taken or not, and a move, not a multiplication, so an inf is dropped
// as exactly as by an integer mask).
//
// Operands: the mode's constants (RealMode: z, z^B, z^W, z^e, z^(e+B), a,
// z^B's low word; PairMode in the order its two phases read them: z, z^B,
// z^B low, z^e, z^(e+B), then z^W, 2a), its state words (layout of
// exponential_history.hpp: the head words of consecutive modes consecutive, the
// Q slots apart, consecutive modes' entries of a slot consecutive), ModeKernelSlots,
// the samples y and y_old, and the running total H. Registers s3-s31 are clobbered (the compiler saves s16-s31
// once per call of the enclosing function); s7 holds the +0 the selects move in
// (the bits of a core register's 0).
// Every load and store moves its pointer on (vldmia/vstmia with writeback), so
// a mode costs no address arithmetic.
#pragma once

#include <cstdint>

#include "pide/exponential_segment.hpp"
#include "pide/finite.hpp"

#if PIDE_THUMB2_SELECTS && defined(__ARM_FEATURE_FMA) && !defined(PIDE_PORTABLE_EXPONENTIAL)
#define PIDE_EXPONENTIAL_MODES_IN_ASM 1
#else
#define PIDE_EXPONENTIAL_MODES_IN_ASM 0
#endif

#if PIDE_EXPONENTIAL_MODES_IN_ASM
namespace pide::detail {

// A real mode's head words are read and written as 8 words, a pair's as 8 + 6.
static_assert(kRealHeadWords == 8 && kPairHeadWords == 7, "the kernels' head words");

/// A segment's step as the kernels read it: the flags as an APSR word (N: block start,
/// Z: rebuild, C: Horner term; msr APSR_nzcvq also clears the sticky Q flag, which nothing
/// here reads), and the first mode's entries of the Q slots written (current block), read by
/// Horner and read by the rebuild; the kernels move them on by one entry per mode.
template <class Scalar>
struct ModeKernelSlots {
    std::uint32_t flags;
    Scalar* slot;
    const Scalar* term;
    const Scalar* previous;
};

/// A real mode's step: constants at %[m] (7 words: z zB zW ze zeB a zBlow), head words at %[st]
/// (Sr P R Rl Z D Zl P_low), its Q entries at %[slot], %[term], %[previous]; adds Re(a S) to
/// %[total] and moves the five pointers past the mode.
#define PIDE_REAL_MODE_BODY                                         \
    "vldmia %[m]!, {s16-s22}\n\t" /* z zB zW ze zeB a zBlow */      \
    "vldmia %[st], {s8-s15}\n\t"  /* Sr P R Rl Z D Zl P_low */      \
    "vldmia %[term]!, {s24}\n\t"                                    \
    "vldmia %[previous]!, {s23}\n\t"                                \
    "msr APSR_nzcvq, %[flags]\n\t"                                  \
    "it cc\n\t"                                                     \
    "vmovcc.f32 s24, s7\n\t" /* term: 0 off the Horner positions */ \
    "vmov.f32 s25, s24\n\t"                                         \
    "vfma.f32 s25, s22, s10\n\t"                                    \
    "vfma.f32 s25, s17, s10\n\t" /* zB R + (zBlow R + term) */      \
    "itttt mi\n\t"                                                  \
    "vmovmi.f32 s9, s7\n\t"   /* P kept: 0 at a block start */      \
    "vmovmi.f32 s15, s7\n\t"  /* and P_low */                       \
    "vmovmi.f32 s11, s10\n\t" /* R latched */                       \
    "vmovmi.f32 s25, s24\n\t" /* R restarts with the term */        \
    "vmov.f32 s10, s25\n\t"                                         \
    "vmul.f32 s26, s16, s9\n\t" /* product */                       \
    "vmov.f32 s27, s26\n\t"                                         \
    "vfnms.f32 s27, s16, s9\n\t" /* its rounding */                 \
    "vadd.f32 s9, s26, %[y]\n\t" /* P = product + y */              \
    "vsub.f32 s28, s9, s26\n\t"  /* y virtual */                    \
    "vsub.f32 s29, s9, s28\n\t"                                     \
    "vsub.f32 s29, s26, s29\n\t"                                    \
    "vsub.f32 s28, %[y], s28\n\t"                                   \
    "vadd.f32 s29, s29, s28\n\t" /* the sum's rounding */           \
    "vadd.f32 s31, s27, s29\n\t"                                    \
    "vfma.f32 s31, s16, s15\n\t" /* P_low */                        \
    "vadd.f32 s27, s9, s31\n\t"  /* P + P_low, the block sum */     \
    "vstmia %[slot]!, {s27}\n\t"                                    \
    "vfma.f32 s27, s19, s23\n\t"                                    \
    "vfma.f32 s27, s20, s11\n\t" /* rebuilt S_r */                  \
    "vmul.f32 s28, s16, s12\n\t" /* next = z Z */                   \
    "vmov.f32 s30, s28\n\t"                                         \
    "vfnms.f32 s30, s16, s12\n\t"                                   \
    "vfma.f32 s30, s16, s14\n\t" /* Z_low */                        \
    "vmov.f32 s29, %[y]\n\t"                                        \
    "vfms.f32 s29, s18, %[y_old]\n\t"                               \
    "vfma.f32 s29, s16, s13\n\t" /* D */                            \
    "itttt eq\n\t"                                                  \
    "vmoveq.f32 s8, s27\n\t"                                        \
    "vmoveq.f32 s28, #1.0\n\t"                                      \
    "vmoveq.f32 s29, s7\n\t"                                        \
    "vmoveq.f32 s30, s7\n\t"                                        \
    "vmov.f32 s26, s29\n\t"                                         \
    "vfma.f32 s26, s30, s8\n\t"                                     \
    "vfma.f32 s26, s28, s8\n\t"                                     \
    "vfma.f32 %[total], s21, s26\n\t"                               \
    "vstmia %[st]!, {s8-s11}\n\t"                                   \
    "vstmia %[st]!, {s28-s31}\n\t"

/// Phase A of a complex pair: Horner, the block start, P, the Q slot and the rebuild of S_r.
/// Constants z zB zBlow ze zeB at m (10 words), head words 0..7 (Sr P R Rl) at st; leaves S_r
/// in s8, s9, the flags set, and m and st past what it read.
#define PIDE_PAIR_PHASE_A                                                                    \
    "vldmia %[m]!, {s16-s25}\n\t" /* z s16,17 zB s18,19 zBlow s20,21 ze s22,23 zeB s24,25 */ \
    "vldmia %[st], {s8-s15}\n\t"  /* Sr s8,9 P s10,11 R s12,13 Rl s14,15 */                  \
    "vldmia %[term]!, {s26-s27}\n\t"                                                         \
    "vldmia %[previous]!, {s28-s29}\n\t"                                                     \
    "msr APSR_nzcvq, %[flags]\n\t"                                                           \
    "itt cc\n\t"                                                                             \
    "vmovcc.f32 s26, s7\n\t"                                                                 \
    "vmovcc.f32 s27, s7\n\t" /* term */                                                      \
    "vmov.f32 s30, s26\n\t"                                                                  \
    "vfms.f32 s30, s21, s13\n\t"                                                             \
    "vfma.f32 s30, s20, s12\n\t"                                                             \
    "vmov.f32 s31, s27\n\t"                                                                  \
    "vfma.f32 s31, s21, s12\n\t"                                                             \
    "vfma.f32 s31, s20, s13\n\t" /* zBlow R + term */                                        \
    "vfms.f32 s30, s19, s13\n\t"                                                             \
    "vfma.f32 s30, s18, s12\n\t"                                                             \
    "vfma.f32 s31, s19, s12\n\t"                                                             \
    "vfma.f32 s31, s18, s13\n\t" /* zB R + (zBlow R + term) */                               \
    "itttt mi\n\t"                                                                           \
    "vmovmi.f32 s10, s7\n\t"                                                                 \
    "vmovmi.f32 s11, s7\n\t" /* P kept: 0 at a block start */                                \
    "vmovmi.f32 s14, s12\n\t"                                                                \
    "vmovmi.f32 s15, s13\n\t" /* R latched */                                                \
    "itt mi\n\t"                                                                             \
    "vmovmi.f32 s30, s26\n\t"                                                                \
    "vmovmi.f32 s31, s27\n\t" /* R restarts with the term */                                 \
    "vmov.f32 s12, s30\n\t"                                                                  \
    "vmov.f32 s13, s31\n\t"                                                                  \
    "vmov.f32 s3, %[y]\n\t"                                                                  \
    "vfms.f32 s3, s17, s11\n\t"                                                              \
    "vfma.f32 s3, s16, s10\n\t"                                                              \
    "vmul.f32 s4, s17, s10\n\t"                                                              \
    "vfma.f32 s4, s16, s11\n\t"                                                              \
    "vmov.f32 s10, s3\n\t"                                                                   \
    "vmov.f32 s11, s4\n\t" /* P = z P + y */                                                 \
    "vstmia %[slot]!, {s10-s11}\n\t"                                                         \
    "vmov.f32 s3, s10\n\t"                                                                   \
    "vfms.f32 s3, s23, s29\n\t"                                                              \
    "vfma.f32 s3, s22, s28\n\t"                                                              \
    "vmov.f32 s4, s11\n\t"                                                                   \
    "vfma.f32 s4, s23, s28\n\t"                                                              \
    "vfma.f32 s4, s22, s29\n\t" /* ze Q_prev + P */                                          \
    "vfms.f32 s3, s25, s15\n\t"                                                              \
    "vfma.f32 s3, s24, s14\n\t"                                                              \
    "vfma.f32 s4, s25, s14\n\t"                                                              \
    "vfma.f32 s4, s24, s15\n\t" /* rebuilt S_r */                                            \
    "itt eq\n\t"                                                                             \
    "vmoveq.f32 s8, s3\n\t"                                                                  \
    "vmoveq.f32 s9, s4\n\t"                                                                  \
    "vstmia %[st]!, {s8-s15}\n\t"

/// Phase B: the power Z (with its low word), the slide D and the output. Constants zW s18,19 and
/// 2a s20,21 at m, head words 8..13 (Z D Zl) at st; z in s16,17 and S_r in s8,9 from phase A.
#define PIDE_PAIR_PHASE_B                                           \
    "vldmia %[m]!, {s18-s21}\n\t"                                   \
    "vldmia %[st], {s22-s27}\n\t" /* Z s22,23 D s24,25 Zl s26,27 */ \
    "vmul.f32 s5, s17, s23\n\t"   /* t = Im z Im Z */               \
    "vmul.f32 s6, s17, s22\n\t"   /* u = Im z Re Z */               \
    "vmov.f32 s10, s5\n\t"                                          \
    "vfnms.f32 s10, s16, s22\n\t"                                   \
    "vmov.f32 s11, s6\n\t"                                          \
    "vfma.f32 s11, s16, s23\n\t" /* next = z Z */                   \
    "vmov.f32 s14, s10\n\t"                                         \
    "vfnms.f32 s14, s16, s22\n\t"                                   \
    "vsub.f32 s14, s14, s5\n\t"                                     \
    "vmov.f32 s3, s5\n\t"                                           \
    "vfnms.f32 s3, s17, s23\n\t"                                    \
    "vsub.f32 s14, s14, s3\n\t"                                     \
    "vmov.f32 s15, s11\n\t"                                         \
    "vfnms.f32 s15, s16, s23\n\t"                                   \
    "vadd.f32 s15, s15, s6\n\t"                                     \
    "vmov.f32 s3, s6\n\t"                                           \
    "vfnms.f32 s3, s17, s22\n\t"                                    \
    "vadd.f32 s15, s15, s3\n\t" /* the rounding of next */          \
    "vfms.f32 s14, s17, s27\n\t"                                    \
    "vfma.f32 s14, s16, s26\n\t"                                    \
    "vfma.f32 s15, s17, s26\n\t"                                    \
    "vfma.f32 s15, s16, s27\n\t" /* Z_low */                        \
    "vmov.f32 s12, %[y]\n\t"                                        \
    "vfms.f32 s12, s18, %[y_old]\n\t"                               \
    "vnmul.f32 s13, s19, %[y_old]\n\t"                              \
    "vfms.f32 s12, s17, s25\n\t"                                    \
    "vfma.f32 s12, s16, s24\n\t"                                    \
    "vfma.f32 s13, s17, s24\n\t"                                    \
    "vfma.f32 s13, s16, s25\n\t" /* D */                            \
    "itttt eq\n\t"                                                  \
    "vmoveq.f32 s10, #1.0\n\t"                                      \
    "vmoveq.f32 s11, s7\n\t"                                        \
    "vmoveq.f32 s12, s7\n\t"                                        \
    "vmoveq.f32 s13, s7\n\t"                                        \
    "itt eq\n\t"                                                    \
    "vmoveq.f32 s14, s7\n\t"                                        \
    "vmoveq.f32 s15, s7\n\t"                                        \
    "vstmia %[st]!, {s10-s15}\n\t"                                  \
    "vmov.f32 s3, s12\n\t"                                          \
    "vfms.f32 s3, s15, s9\n\t"                                      \
    "vfma.f32 s3, s14, s8\n\t"                                      \
    "vmov.f32 s4, s13\n\t"                                          \
    "vfma.f32 s4, s15, s8\n\t"                                      \
    "vfma.f32 s4, s14, s9\n\t" /* Z_low S_r + D */                  \
    "vfms.f32 s3, s11, s9\n\t"                                      \
    "vfma.f32 s3, s10, s8\n\t"                                      \
    "vfma.f32 s4, s11, s8\n\t"                                      \
    "vfma.f32 s4, s10, s9\n\t" /* S */                              \
    "vfms.f32 %[total], s21, s4\n\t"                                \
    "vfma.f32 %[total], s20, s3"

// The operands of both loops: a segment's modes of one kind, count of them from m on, every one
// with the step s.
#define PIDE_MODE_LOOP_OPERANDS                                                                                   \
    : [total] "+t"(total), [m] "+r"(m), [st] "+r"(st), [count] "+r"(count), [slot] "+r"(slot), [term] "+r"(term), \
      [previous] "+r"(previous)                                                                                   \
    : [flags] "r"(s.flags), [zero] "r"(0u), [y] "t"(y), [y_old] "t"(y_old)                                                        \
    : "cc", "memory", "s3", "s4", "s5", "s6", "s7", "s8", "s9", "s10", "s11", "s12", "s13", "s14", "s15", "s16",      \
      "s17", "s18", "s19", "s20", "s21", "s22", "s23", "s24", "s25", "s26", "s27", "s28", "s29", "s30", "s31"

// One loop over count modes (the body moves every pointer past its mode).
#define PIDE_MODE_LOOP(body)                    \
    "vmov s7, %[zero]\n\t" /* s7 = +0 */        \
    "cmp %[count], #0\n\tbeq 2f\n\t"            \
    "1:\n\t" body                               \
    "subs %[count], %[count], #1\n\tbne 1b\n\t" \
    "2:"

/// count real modes from m on (7 words of constants, 8 head words each) with their Q entries at
/// s's pointers (consecutive modes' entries consecutive): total += Re(a S) of each; m and st end
/// past them.
[[gnu::always_inline]] inline void real_modes_kernel(const float*& m, float*& st, std::uint32_t count,
                                                     const ModeKernelSlots<float>& s, float y, float y_old,
                                                     float& total) noexcept {
    float* slot = s.slot;
    const float* term = s.term;
    const float* previous = s.previous;
    __asm__ volatile(PIDE_MODE_LOOP(PIDE_REAL_MODE_BODY) PIDE_MODE_LOOP_OPERANDS);
}

/// The same for count complex pairs (14 words of constants, 14 head words and 2 words per Q
/// entry each); total += 2 Re(a S) of each (the stored residue is 2a).
[[gnu::always_inline]] inline void pair_modes_kernel(const float*& m, float*& st, std::uint32_t count,
                                                     const ModeKernelSlots<float>& s, float y, float y_old,
                                                     float& total) noexcept {
    float* slot = s.slot;
    const float* term = s.term;
    const float* previous = s.previous;
    __asm__ volatile(PIDE_MODE_LOOP(PIDE_PAIR_PHASE_A PIDE_PAIR_PHASE_B "\n\t") PIDE_MODE_LOOP_OPERANDS);
}

#undef PIDE_PAIR_PHASE_A
#undef PIDE_PAIR_PHASE_B
#undef PIDE_MODE_LOOP
#undef PIDE_MODE_LOOP_OPERANDS
#undef PIDE_REAL_MODE_BODY

}  // namespace pide::detail
#endif
