// pide/host_sim/run_outputs.hpp - one run's folder: CSV files, summary and plots.
//
//   DIR/trace.csv  DIR/field.csv  DIR/summary.txt
//   DIR/field_map.svg  DIR/field_surface.svg  DIR/norm.svg  DIR/input.svg
// Each file is written to a temporary and renamed (pide::gains::write_file_atomic),
// so an interrupted run never leaves a partial file; host_sim writes them into an
// OutputSet's staging folder (output_set.hpp), so DIR never mixes two runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pide/host_sim/run_summary.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

/// The names written by write_run_outputs, in order.
const std::vector<std::string>& run_output_files();

/// scenario: which plots mark t_F (run_plots.hpp); faults: the --faults value of
/// the run, for summary.txt (empty: none).
RunSummary write_run_outputs(const std::filesystem::path& dir, const pide::sim::RunResult& result, double period_s,
                             const std::string& caption, pide::sim::Scenario scenario, const std::string& faults = {});

/// Field sampling for a run of length t_end_s: about every 0.05 time units, at most 601 times,
/// at field_points positions (spacing 0.02).
std::size_t field_times_for(double t_end_s);
inline constexpr std::size_t field_points = 51;

}  // namespace pide::host_sim
