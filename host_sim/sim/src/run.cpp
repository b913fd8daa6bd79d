#include "pide/sim/run.hpp"

#include "pide/gains/table_budget.hpp"
#include "pide/runtime_controller.hpp"
#include "pide/sim/nominal_law.hpp"

#include <optional>

namespace pide::sim {

RunResult run(const pide::gains::Config& config, Scenario scenario, const RunSettings& settings) {
    // The table budget first, in every scenario: a configuration over it is refused (as gains_gen and
    // verify refuse it) before the run settings are checked or any plant is built.
    pide::gains::check_table_budget(config);
    const std::optional<ControllerDesign> design =
        scenario == Scenario::compensated ? std::optional(controller_design(config)) : std::nullopt;
    LoopSpec spec = make_loop_spec(config, settings);
    RunResult result;
    switch (scenario) {
    case Scenario::open: result = simulate(spec, [](std::span<const double>) { return 0.0; }); break;
    case Scenario::nominal: {
        if (config.feedback == pide::Feedback::outlet)
            throw std::invalid_argument(config.source_path +
                                        ": feedback = outlet: the nominal law reads sensors "
                                        "along the plant; run it from a state-feedback configuration");
        const NominalLaw law(config.plant(), config.sensor_count);
        result = simulate(spec, [&law](std::span<const double> samples) { return law(samples); });
        break;
    }
    case Scenario::compensated: {
        const pide::RuntimeParameters& parameters = design->parameters;
        if (design->injection_gain) spec.reference = reference_observer_spec(config, *design);
        if (config.scalar_is_double) {
            pide::RuntimeController<double> controller(parameters);
            preload_loop(controller, parameters, spec);
            result = simulate(spec, controller_law(controller), {}, controller_status(controller));
        } else {
            pide::RuntimeController<float> controller(parameters);
            preload_loop(controller, parameters, spec);
            result = simulate(spec, controller_law(controller), {}, controller_status(controller));
        }
        break;
    }
    }
    set_design_times(result, config);
    return result;
}

}  // namespace pide::sim
