// pide/host_sim/paper_experiments.hpp - the paper's experiment set.
//
//   folder                        config               scenario     t_end  true delays
//   case_i_open                   paper_case_i.conf    open         12     design
//   case_ii_open                  paper_case_ii.conf   open         12     design
//   case_i_nominal                paper_case_i.conf    nominal      12     design
//   case_ii_nominal               paper_case_ii.conf   nominal      12     design
//   case_i_compensated            paper_case_i.conf    compensated  30     design
//   case_ii_compensated           paper_case_ii.conf   compensated  30     design
//   case_i_delays_underestimated  paper_case_i.conf    compensated  30     D1 + 0.1, D2 + 0.1
//   case_i_delays_overestimated   paper_case_i.conf    compensated  30     D1 - 0.1, D2 - 0.1
//   case_i_outlet                 paper_case_i_outlet.conf   compensated  30  design (outlet sensor only)
//   case_ii_outlet                paper_case_ii_outlet.conf  compensated  30  design (outlet sensor only)
//   case_i_outlet_noise           paper_case_i_outlet.conf   compensated  30  design, noise sigma 1e-3 on y
// ("underestimated": the design delays are 0.1 below the true ones.) The runs are
// independent of each other; the outlet runs feed the section of outlet_section.hpp,
// case_i_compensated and case_i_outlet the PIL runs of target_section.hpp.
// run_paper() writes one folder per run (run_outputs.hpp), the comparison and
// gains figures in DIR (paper_figures.hpp) and DIR/index.html, which links
// the configurations relative to DIR and the gain tables in DIR/gains/.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "pide/host_sim/run_summary.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

struct PaperRun {
    std::string folder;
    std::string config_file;
    pide::sim::Scenario scenario;
    double t_end_s;
    double delay_offset_s;  ///< added to both design delays to get the plant's
    std::string caption;
    double noise_sigma = 0.0;  ///< Gaussian noise on the outlet sample (seed 1)
};

/// sigma of the paper's noisy outlet run.
inline constexpr double kPaperOutletNoise = 1e-3;

const std::vector<PaperRun>& paper_runs();

/// <folder of the running executable>/../share/pide/configs (an installed
/// host_sim's data), or empty where the executable's path is unknown.
std::filesystem::path installed_configs_dir();

/// --configs if given, else ./configs when it holds the paper configurations,
/// else installed_configs_dir() when it does; else a UsageError (no path of
/// the build machine is built in).
std::filesystem::path resolve_configs_dir(const std::optional<std::filesystem::path>& given);

/// Runs everything into out_dir on `workers` threads (0: one per core; the
/// files do not depend on it), prints one progress line per run to `progress`
/// in the list's order.
/// page_dir is where index.html will be read (its links are relative to it):
/// host_sim --paper writes into an OutputSet's staging folder and moves the set
/// into page_dir.
/// pil_images: the folder of the PIL images of the section "On the target"
/// (target_section.hpp); without it the section says it was skipped.
void run_paper(const std::filesystem::path& configs_dir, const std::filesystem::path& out_dir, std::ostream& progress,
               const std::filesystem::path& page_dir, std::size_t workers = 0,
               const std::optional<std::filesystem::path>& pil_images = std::nullopt);

}  // namespace pide::host_sim
