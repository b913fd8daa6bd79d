#include "pide/gains/digest.hpp"
#include "pide/gains/table_budget.hpp"
#include "pide/sim/pil_target.hpp"
#include "pide/sim/run.hpp"

namespace pide::sim {

// The loop of run()'s compensated scenario with the target as the law: the same plant,
// initial data, preload and reference observer, so the two runs differ only in the controller.
RunResult run_pil(const pide::gains::Config& config, const RunSettings& settings, const PilSettings& pil) {
    pide::gains::check_table_budget(config);
    const ControllerDesign design = controller_design(config);
    LoopSpec spec = make_loop_spec(config, settings);
    if (design.injection_gain) spec.reference = reference_observer_spec(config, design);
    PilTarget target(pil, {pide::gains::config_digest(config), config.sensor_count, config.source_path});
    preload_loop(target, design.parameters, spec);
    RunResult result = simulate(spec, controller_law(target), {}, controller_status(target));
    target.finish();
    set_design_times(result, config);
    result.pil =
        PilRecord{target.step_instructions(), target.ticks_per_instruction(), target.scalar_bytes(), pil.cpu_hz};
    return result;
}

}  // namespace pide::sim
