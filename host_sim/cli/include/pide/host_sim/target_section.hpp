// pide/host_sim/target_section.hpp - the paper page's section "On the target": the
// compensated case (i) runs, state and outlet feedback, once more with the
// controller on the emulated Cortex-M4F (processor-in-the-loop, pil_target.hpp).
//
//   folder                      config                      image (in the images folder)
//   case_i_compensated_pil      paper_case_i.conf           pide_paper_case_i_pil.elf
//   case_i_outlet_pil           paper_case_i_outlet.conf    pide_paper_case_i_outlet_pil.elf
//
// Each PIL run has the host run's settings (t_end 30, design delays) and is
// compared with it: max |dU| / max |U| over the run, ||u|| at the end; the
// target's instructions per step (min, mean, max) and the CPU load of the longest
// step at kDefaultCpuHz. Figure target_norms.svg: ||u(t)|| of host and target,
// both configurations, on a log axis. The emulator is
//
//     qemu-system-arm -machine mps2-an386 -nographic -monitor none -serial null
//         -semihosting-config enable=on,target=native -icount shift=7 -kernel IMAGE
//
// found on PATH. Without an images folder, without qemu-system-arm or without an
// image, the section says so and what it would show, and nothing is run.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "pide/host_sim/index_page.hpp"
#include "pide/gains/config.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

/// Image file names the section runs, by host run folder.
const std::map<std::string, std::string>& paper_pil_images();

/// results: the paper runs by folder; configs by file name (paper_case_i.conf, ...).
IndexSection write_target_section(const std::filesystem::path& out_dir,
                                  const std::map<std::string, pide::sim::RunResult>& results,
                                  const std::map<std::string, pide::gains::Config>& configs,
                                  const std::optional<std::filesystem::path>& images_dir);

/// The executable `name` in a directory of $PATH, if any.
std::optional<std::filesystem::path> find_on_path(const std::string& name);

}  // namespace pide::host_sim
