#include "pide/cli/modes.hpp"

#include <cmath>
#include <ostream>
#include <stdexcept>

#include "pide/cli/app.hpp"
#include "pide/cli/paper_experiments.hpp"
#include "pide/cli/run_outputs.hpp"
#include "pide/gains/config.hpp"
#include "pide/plot/text_format.hpp"
#include "pide/sim/run.hpp"
#include "pide/sim/verify.hpp"

namespace pide::cli {

namespace {

using pide::plot::compact_number;

std::string scenario_word(pide::sim::Scenario s) {
    switch (s) {
        case pide::sim::Scenario::open: return "open";
        case pide::sim::Scenario::nominal: return "nominal";
        case pide::sim::Scenario::compensated: return "compensated";
    }
    return "?";
}

bool all_finite(const pide::sim::RunResult& result) {
    for (const auto& row : result.trace) {
        if (!std::isfinite(row.u_norm) || !std::isfinite(row.input) || !std::isfinite(row.outlet)) return false;
    }
    return true;
}

std::string given_run_settings(const Options& options) {
    std::string text = "--config " + options.config.string();
    if (options.plant_grid) text += ", --plant-grid " + std::to_string(*options.plant_grid);
    if (options.d1_true_s) text += ", --d1-true " + compact_number(*options.d1_true_s, 9);
    if (options.d2_true_s) text += ", --d2-true " + compact_number(*options.d2_true_s, 9);
    if (options.t_end_s) text += ", --t-end " + compact_number(*options.t_end_s, 9);
    return text;
}

}  // namespace

double default_t_end_s(pide::sim::Scenario scenario) {
    return scenario == pide::sim::Scenario::compensated ? 30.0 : 12.0;
}

int run_single(const Options& options, std::ostream& out) {
    const pide::gains::Config config = pide::gains::load_config(options.config);
    pide::sim::RunSettings settings;
    settings.t_end_s = options.t_end_s.value_or(default_t_end_s(options.scenario));
    settings.d1_true_s = options.d1_true_s;
    settings.d2_true_s = options.d2_true_s;
    settings.plant_grid = options.plant_grid;
    const double d1 = options.d1_true_s.value_or(config.input_delay_s);
    const double d2 = options.d2_true_s.value_or(config.state_delay_s);
    if (options.u0) settings.initial.u0 = [e = *options.u0](double x) { return e(x); };
    if (options.v0) settings.initial.input_history = [e = *options.v0, d1](double tau) { return e(1.0 + tau / d1); };
    if (options.p0) settings.initial.outlet_history = [e = *options.p0, d2](double tau) { return e(1.0 + tau / d2); };
    settings.field_times = field_times_for(settings.t_end_s);
    settings.field_points = field_points;
    pide::sim::RunResult result;
    try {
        result = pide::sim::run(config, options.scenario, settings);
    } catch (const std::invalid_argument& e) {
        throw UsageError("the simulator refused the run settings (" + given_run_settings(options) + "): " + e.what());
    }
    const std::string caption = options.config.filename().string() + ", " + scenario_word(options.scenario) +
                                ", plant D1 = " + compact_number(d1) + ", D2 = " + compact_number(d2);
    const RunSummary summary = write_run_outputs(options.out, result, config.period_s, caption);
    out << summary_text(summary);
    out << "wrote";
    for (const std::string& name : run_output_files()) out << " " << (options.out / name).string();
    out << "\n";
    if (!all_finite(result)) {
        out << "the run produced non-finite values\n";
        return exit_rejected;
    }
    return exit_ok;
}

int run_paper_mode(const Options& options, std::ostream& out) {
    run_paper(resolve_configs_dir(options.configs_dir), options.out, out);
    return exit_ok;
}

int run_verify(const Options& options, std::ostream& out) {
    const pide::gains::Config config = pide::gains::load_config(options.config);
    pide::sim::VerifySettings settings;
    if (options.t_end_s) settings.horizon_s = *options.t_end_s;
    if (options.seed) settings.seed = *options.seed;
    settings.plant_grid = options.plant_grid;
    const pide::sim::VerifyResult result = pide::sim::verify(config, settings);
    out << "growth_per_unit_time = " << compact_number(result.growth_per_unit_time, 6) << "\n";
    out << "accept_below = " << compact_number(1.0 - settings.margin, 6) << "\n";
    out << "simulated_s = " << compact_number(result.simulated_s, 6) << "\n";
    out << "windows = " << result.window_growth.size() << "\n";
    out << "plant_grid = " << result.plant_grid << "\n";
    out << (result.accepted ? "accepted" : "rejected: the sampled closed loop is not stable with margin") << "\n";
    return result.accepted ? exit_ok : exit_rejected;
}

}  // namespace pide::cli
