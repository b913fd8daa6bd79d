// pide/host_sim/pil_load.hpp - the per-step instruction counts of a processor-in-the-loop
// run, against the period's budget at the target's clock.
//
//     budget       = T * cpu_hz                       (cycles of one period)
//     load         = max_k instructions_k / budget    (as a percentage; instructions
//                                                      taken as cycles: CPI 1, no wait states)
//     deadline met = max_k instructions_k <= budget
// min, max and mean are over every step of the run, the first (priming) step included.
#pragma once

#include <cstddef>
#include <string>

#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

struct PilLoad {
    std::size_t steps = 0;
    double min_instructions = 0.0, max_instructions = 0.0, mean_instructions = 0.0;
    std::size_t steps_at_max = 0;  ///< steps that took max_instructions
    double ticks_per_instruction = 0.0;
    std::size_t scalar_bytes = 0;
    double cpu_hz = 0.0;
    double budget_cycles = 0.0;
    double load_percent = 0.0;       ///< of the longest step
    double mean_load_percent = 0.0;  ///< of the mean step
    bool deadline_met = true;
};

PilLoad pil_load(const pide::sim::PilRecord& record, double period_s);

/// "pil_... = value" lines for summary.txt.
std::string pil_load_text(const PilLoad& load);

}  // namespace pide::host_sim
