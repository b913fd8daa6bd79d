#include "pide/host_sim/pil_load.hpp"

#include <algorithm>
#include <cstdio>

namespace pide::host_sim {

PilLoad pil_load(const pide::sim::PilRecord& record, double period_s) {
    PilLoad load;
    load.steps = record.step_instructions.size();
    load.ticks_per_instruction = record.ticks_per_instruction;
    load.scalar_bytes = record.scalar_bytes;
    load.cpu_hz = record.cpu_hz;
    load.budget_cycles = period_s * record.cpu_hz;
    if (load.steps == 0) return load;
    const auto [low, high] = std::minmax_element(record.step_instructions.begin(), record.step_instructions.end());
    load.min_instructions = *low;
    load.max_instructions = *high;
    double sum = 0.0;
    for (const std::uint32_t n : record.step_instructions) {
        sum += n;
        load.steps_at_max += n == *high ? 1 : 0;
    }
    load.mean_instructions = sum / static_cast<double>(load.steps);
    load.load_percent = 100.0 * load.max_instructions / load.budget_cycles;
    load.mean_load_percent = 100.0 * load.mean_instructions / load.budget_cycles;
    load.deadline_met = load.max_instructions <= load.budget_cycles;
    return load;
}

std::string pil_load_text(const PilLoad& load) {
    char buffer[160];
    std::string text;
    const auto add = [&](const char* key, double value) {
        std::snprintf(buffer, sizeof buffer, "%s = %.9g\n", key, value);
        text += buffer;
    };
    add("pil_steps", static_cast<double>(load.steps));
    add("pil_instructions_min", load.min_instructions);
    add("pil_instructions_max", load.max_instructions);
    add("pil_instructions_mean", load.mean_instructions);
    add("pil_steps_at_max", static_cast<double>(load.steps_at_max));
    std::snprintf(buffer, sizeof buffer, "pil_ticks_per_instruction = %.6g (%s)\n", load.ticks_per_instruction,
                  load.ticks_per_instruction > 2.0 ? "exact counts" : "counts to within 1/ticks");
    text += buffer;
    text += std::string("pil_scalar = ") + (load.scalar_bytes == 8 ? "double" : "float") + "\n";
    add("pil_cpu_hz", load.cpu_hz);
    add("pil_period_cycles", load.budget_cycles);
    add("pil_cpu_load_percent", load.load_percent);
    add("pil_mean_cpu_load_percent", load.mean_load_percent);
    text += std::string("pil_deadline_met = ") + (load.deadline_met ? "1" : "0") + "\n";
    return text;
}

}  // namespace pide::host_sim
