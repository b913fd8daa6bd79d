// pide/host_sim/modes.hpp - one function per host_sim mode; each returns the exit code.
//
//   single run  --config --scenario --out   (t_end default: 12 open/nominal, 30 compensated)
//   paper       --paper --out [--configs]
//   verify      --verify --config            (t_end = power-iteration horizon, default
//                                             max(60, 3 t_F, 8 windows); exit 4 inconclusive)
//   sweep       --sweep --config --out      (offsets default: -0.2:0.2:5 on both delays,
//                                            t_end = horizon per point, default as verify)
//   repair      --repair --out              (finish an interrupted commit, remove scratch folders)
#pragma once

#include <iosfwd>
#include <vector>

#include "pide/host_sim/options.hpp"
#include "pide/gains/config.hpp"
#include "pide/sim/verify.hpp"

#include <string>
#include <string_view>

namespace pide::host_sim {

/// The lines "host_sim: recovered: ..." for what OutputSet's repair of DIR did.
void print_notes(std::ostream& out, const std::vector<std::string>& notes);

/// Default run length for a scenario when --t-end is not given.
double default_t_end_s(pide::sim::Scenario scenario);

/// -0.2, -0.1, 0, 0.1, 0.2: the sweep's offsets when none are given.
std::vector<double> default_sweep_offsets_s();

int run_single(const Options& options, std::ostream& out);
int run_paper_mode(const Options& options, std::ostream& out);
int run_verify(const Options& options, std::ostream& out);
int run_sweep(const Options& options, std::ostream& out);
int run_repair(const Options& options, std::ostream& out);

/// The line --verify and --sweep print when the configuration's saturation was not applied
/// ("saturation = not applied: the verdict is on the linear loop ...").
std::string saturation_note(const pide::gains::Config& config);

/// UsageError naming option when settings.horizon_s is below verify's minimum for config.
void check_verify_horizon(const pide::gains::Config& config, const pide::sim::VerifySettings& settings,
                          std::string_view option);

}  // namespace pide::host_sim
