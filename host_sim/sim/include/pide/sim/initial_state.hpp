// pide/sim/initial_state.hpp - the paper's initial data, used where the caller gives none:
//
//     u0(x) = sin(2 pi x)
//     U(tau) = v0(1 + tau/D1),      v0(s) = 0.02 sin(pi s)
//     u(1, tau) = p0(1 + tau/D2),   p0(s) = cos(3 pi s / 2)
//
// with D1, D2 the true plant delays; and random data for the power iteration.
#pragma once

#include "pide/sim/run_types.hpp"

#include <cstdint>

namespace pide::sim {

/// Fills the empty functions of given with the paper's defaults.
InitialState complete_initial_state(const InitialState& given, double d1_s, double d2_s);

/// Random smooth-free data: independent uniform(-1, 1) values on a grid of
/// spacing resolution_s (nodes of u0 and of both histories), piecewise linear.
InitialState random_initial_state(std::uint64_t seed, double resolution_s, double d1_s, double d2_s);

}  // namespace pide::sim
