// pide/sim/run.hpp - one closed-loop run of a configuration.
//
//     run(config, scenario, settings)   open: U = 0; nominal: NominalLaw; compensated:
//                                       pide::RuntimeController with tables solved now
//     run_generated<Gains>(config, s)   compensated with pide::Controller<Gains>, the
//                                       constexpr tables of a generated header
//                                       (host-in-the-loop); config gives the plant
//     run_pil(config, settings, pil)    compensated with the controller on the target: a
//                                       child process speaking pide/pil_protocol.hpp
//                                       (pil_target.hpp); result.pil holds its counts
//
// Both controllers are preloaded with the initial input and outlet histories.
// run() refuses a configuration over its max_table_bytes (pide::gains::ConfigError)
// in every scenario, before anything else.
#pragma once

#include "pide/controller.hpp"
#include "pide/gains/config.hpp"
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/loop_setup.hpp"
#include "pide/sim/pil_target.hpp"
#include "pide/sim/run_types.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace pide::sim {

RunResult run(const pide::gains::Config& config, Scenario scenario, const RunSettings& settings);

/// Throws PilError (pil_target.hpp) when the target fails, times out or answers out of protocol.
RunResult run_pil(const pide::gains::Config& config, const RunSettings& settings, const PilSettings& pil);

template <class Gains>
RunResult run_generated(const pide::gains::Config& config, const RunSettings& settings) {
    const auto differs = [](double a, double b) { return std::fabs(a - b) > 1e-12 * (1.0 + std::fabs(b)); };
    if (differs(Gains::period_s, config.period_s) || differs(Gains::input_delay_s, config.input_delay_s) ||
        differs(Gains::state_delay_s, config.state_delay_s) || Gains::sensor_count != config.sensor_count)
        throw std::invalid_argument("run_generated: the gains header does not match configuration " +
                                    config.source_path);
    const LoopSpec spec = make_loop_spec(config, settings);
    auto controller = std::make_unique<pide::Controller<Gains>>();
    preload_histories(*controller, spec.initial, spec.period_s);
    RunResult result = simulate(spec, controller_law(*controller), {}, controller_status(*controller));
    result.finite_time_s = finite_time_s(config);
    result.state_delay_s = config.state_delay_s;
    return result;
}

}  // namespace pide::sim
