// Acceptance band of the target example: the float controller on the target
// against the same law in double on the host, per step,
//     |U_target - U_host| <= kAbsoluteTolerance + kRelativeTolerance |U_host|.
// Float rounding of ~4000 coefficients and of the input-history recursion
// over 4500 steps stays well below this band (measured under QEMU: largest
// error 1.1e-6, 0.18 of the band; the program prints both). The outlet
// example (pide::OutletController, 801 taps, its input recursion through k_u
// over 45 s) has the same band: measured largest error 1.25e-6, 0.18 of it.
#pragma once

namespace pide_example {
inline constexpr double kAbsoluteTolerance = 5e-6;
inline constexpr double kRelativeTolerance = 2e-5;
inline constexpr double kOutletAbsoluteTolerance = 5e-6;
inline constexpr double kOutletRelativeTolerance = 2e-5;
}  // namespace pide_example
