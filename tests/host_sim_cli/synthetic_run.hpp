// Test helper: a RunResult built from closed forms, independent of the simulator.
#pragma once

#include "pide/sim/run_types.hpp"

namespace pide::host_sim::test {

/// trace t_k = k T, k = 0..K, u_norm = exp(-t) except a bump to 5 at t = 1 and
/// a drop to 1e-3 * exp(-t) after t_F; U = sin t; outlet = cos t.
/// field: nt x nx, u = (1 + t) sin(2 pi (x - t)).
pide::sim::RunResult synthetic_run(double period_s, double t_end_s, double finite_time_s, std::size_t nt,
                                   std::size_t nx);

}  // namespace pide::host_sim::test
