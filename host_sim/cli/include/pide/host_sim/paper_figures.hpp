// pide/host_sim/paper_figures.hpp - the figures of the paper page beyond the single runs.
//
// Comparisons (DIR/*.svg, one series per run, each with its own colour, dash
// pattern and symbol; t_F dashed only where the compensated law runs):
//   open_vs_nominal.svg     ||u(t)||, open loop and nominal law, both cases
//   compensated_norms.svg   ||u(t)||, compensated, both cases
//   compensated_inputs.svg  U(t), compensated, both cases (first 12 s)
//   mismatch_norms.svg      ||u(t)||, case (i) with exact and mismatched delays
//   mismatch_inputs.svg     U(t), the same three runs (first 12 s)
//
// Gains (solved here with pide::gains::generate, the same solve as gains_gen):
//   gains_K_<case>.svg, gains_J_<case>.svg   K(x,y) on x <= y and J(s,y) as surfaces
//   gains_J1.svg, gains_G1.svg, gains_J0.svg  the tables J(1,y), G(1,y), J(s,0) of
//                                             both cases at their nodes
// and links to what the paper target's gains_gen writes into DIR/gains/:
// <header>.hpp, <case>.json and <case>/{J1,G1,J0,J.csv,K}.csv (the files found).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pide/host_sim/index_page.hpp"
#include "pide/gains/config.hpp"
#include "pide/plot/line_chart.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

/// An empty chart of the comparisons over t [s] (log axes span up to 20 decades).
pide::plot::LineChart comparison_chart(const std::string& title, pide::plot::Scale scale, const std::string& y_label);

/// Writes the comparison SVGs into out_dir; results by run folder (paper_runs()).
std::vector<IndexFigure> write_comparison_figures(const std::filesystem::path& out_dir,
                                                  const std::map<std::string, pide::sim::RunResult>& results);

struct GainsCase {
    std::string name;         ///< "case_i": gains/case_i/ (CSV), gains/case_i.json
    std::string header_name;  ///< "paper_case_i": gains/paper_case_i.hpp
    std::string caption;      ///< "case (i) D1=1, D2=2"
    const pide::gains::Config* config;
};

/// Solves the kernels of each case, writes the gains figures into out_dir and
/// returns the page section (id "gains").
IndexSection write_gains_section(const std::filesystem::path& out_dir, const std::vector<GainsCase>& cases,
                                 const std::filesystem::path& page_dir);

}  // namespace pide::host_sim
