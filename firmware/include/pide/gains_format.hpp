// pide/gains_format.hpp - the contract between gains_gen and the firmware.
//
// gains_gen writes one header per plant configuration. It includes this file
// and defines, inside the configured namespace (default `pide_gains`):
//
//   inline constexpr std::uint32_t format_version = 2U;         // literal: the version written, checked against pide::kGainsFormatVersion
//   inline constexpr std::uint64_t config_digest  = 0x...ULL;  // FNV-1a 64 of the canonical config
//   using Scalar = float;                                       // or double (`scalar` key)
//   inline constexpr double input_delay_s  = D1;                // [s]
//   inline constexpr double state_delay_s  = D2;                // [s]
//   inline constexpr double period_s       = T;                 // controller sample period [s]
//   inline constexpr std::size_t sensor_count = M;              // point sensors y_j = j/(M-1), j = 0..M-1
//   inline constexpr pide::Quadrature quadrature = pide::Quadrature::simpson_alt;
//   inline constexpr double output_filter_tau_s = 0.0;          // 0: no output filter
//   inline constexpr bool   saturation_enabled  = false;
//   inline constexpr double saturation_lo = 0.0, saturation_hi = 0.0;
//   inline constexpr std::size_t reconstruction_factor = R;     // pide::layout::reconstruction_factor
//   inline constexpr std::size_t spatial_node_count = (M-1)*R + 1;
//   inline constexpr std::size_t outlet_lag_count = pide::layout::delay_grid(D2, T).node_count;
//   inline constexpr std::size_t input_lag_count  = pide::layout::delay_grid(D1, T).node_count;
//   inline constexpr bool source_correction = true;             // only with R > 1 (pide/source_correction.hpp)
//   inline constexpr std::size_t spatial_correction_count = L_s*(M-1);   // 0 without source_correction
//   inline constexpr std::size_t outlet_correction_count  = L_c;         // source_correction_outlet_length, or 0
//   inline constexpr std::array<Scalar, spatial_node_count> j1 = {...};  // J(1, y_i), y_i = i/((M-1)R)
//   inline constexpr std::array<Scalar, outlet_lag_count>   g1 = {...};  // G(1, 1 - lag_m/D2)
//   inline constexpr std::array<Scalar, input_lag_count>    j0 = {...};  // J(lag_m/D1, 0)
//   inline constexpr std::array<Scalar, spatial_correction_count> spatial_correction = {...};
//   inline constexpr std::array<Scalar, outlet_correction_count>  outlet_correction  = {...};
//
//   struct Gains { ... };   // the same names as static members, for pide::Controller<Gains>
//
// Lags are pide::layout::lag_s(m, grid, T): m*T for m = 0..whole_lags, then the
// delay itself as an extra end node when the delay is not a multiple of T.
// j1, g1, j0 hold raw kernel values; quadrature weights are the firmware's job.
// The two correction tables are already law coefficients (added to the spatial
// [L_s][M-1] and outlet [L_c] coefficients): they need c and f, which the
// firmware does not have, and are computed by the firmware's own
// pide::build_source_correction in the generator. L_s is the sensor history
// depth of pide::make_spatial_quadrature.
#pragma once

#include <cstdint>

namespace pide {

/// Bumped whenever the names, meaning or order of the generated constants change.
inline constexpr std::uint32_t kGainsFormatVersion = 2;

/// Quadrature rule used for all three integrals of the control law.
enum class Quadrature : std::uint8_t {
    simpson_alt = 0,  ///< alternative extended Simpson h*(17,59,43,49,48,...,48,49,43,59,17)/48
    simpson = 1,      ///< classic composite Simpson (odd interval counts end with a 3/8 panel)
    trapezoid = 2,
};

}  // namespace pide
