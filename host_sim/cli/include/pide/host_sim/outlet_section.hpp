// pide/host_sim/outlet_section.hpp - the paper page's section "Outlet sensor only".
//
// Runs (paper_experiments.hpp): case_i_outlet, case_ii_outlet (feedback = outlet, the
// outlet controller on y = u(1,t) alone, the reference observer beside it) and
// case_i_outlet_noise (the same with Gaussian noise on y); the state-feedback runs
// case_i_compensated, case_ii_compensated for the comparison. Figures (DIR/*.svg),
// t = 1 (the observer's error is zero from there on) and 1 + t_F (the loop's finite
// time with the observer) marked on each:
//   outlet_norms.svg     ||u(t)|| and ||e(t)|| = ||u - uh|| on a log axis, both cases
//   outlet_noise.svg     case (i): ||u|| and ||e|| with noise, ||u|| without
//   outlet_inputs.svg    U(t), both cases and the noisy run (first 12 s)
//   state_vs_outlet.svg  ||u(t)||: state feedback (sensors) against the outlet alone
// The text gives the key figures: ||u|| at 1 + t_F + 0.05 of the peak, e(1.1)/e(0),
// and the noise gain RMS(||u||) over [1 + t_F, t_end] / sigma.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "pide/host_sim/index_page.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

/// Writes the figures into out_dir; results by run folder; noise_sigma of case_i_outlet_noise.
IndexSection write_outlet_section(const std::filesystem::path& out_dir,
                                  const std::map<std::string, pide::sim::RunResult>& results, double noise_sigma);

/// RMS of ||u(t_k)|| over the trace rows with from_s <= t_k.
double rms_norm_from(const pide::sim::RunResult& result, double from_s);

}  // namespace pide::host_sim
