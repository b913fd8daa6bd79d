// pide/gains/header_writer.hpp - the constexpr gains header (pide/gains_format.hpp).
//
// Layout of the generated text:
//
//     // banner: canonical configuration, digest, solver grid and error estimate
//     //         (outlet feedback: observer and gain grids, the filters' taps and windows)
//     #pragma once, includes
//     namespace <ns> {
//     format_version, generator_version, config_digest, Scalar, delays, period, sensor_count,
//     quadrature, filter, saturation, reconstruction_factor, table sizes,
//     j1, g1, j0, spatial_correction, outlet_correction, k_y, k_u
//                                        std::array<Scalar, N>, shortest round-trip literals
//                                        (the tables of the other feedback kind have N = 0)
//     struct Gains { the same names as static constexpr members };
//     }
//
// Deterministic: no timestamps, no paths, so the same configuration gives a
// byte-identical header (for one gains_gen version).
#pragma once

#include <string>

#include "pide/gains/generate.hpp"

namespace pide::gains {

std::string header_text(const Generated& generated);

}  // namespace pide::gains
