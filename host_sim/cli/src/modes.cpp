#include "pide/host_sim/modes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string_view>
#include <ostream>
#include <stdexcept>
#include <utility>

#include "pide/host_sim/app.hpp"
#include "pide/host_sim/output_set.hpp"
#include "pide/host_sim/paper_experiments.hpp"
#include "pide/host_sim/run_outputs.hpp"
#include "pide/gains/config.hpp"
#include "pide/gains/table_budget.hpp"
#include "pide/plot/text_format.hpp"
#include "pide/sim/run.hpp"
#include "pide/sim/verify.hpp"

namespace pide::host_sim {

namespace {

using pide::plot::compact_number;

constexpr double kShortestRun = 0.1;  // two rows of field.csv, 0.05 apart

bool all_finite(const pide::sim::RunResult& result) {
    for (const auto& row : result.trace) {
        if (!std::isfinite(row.u_norm) || !std::isfinite(row.input) || !std::isfinite(row.outlet)) return false;
    }
    return true;
}

std::string given_run_settings(const Options& options) {
    std::string text = "--config " + echoed(options.config.string());
    if (options.plant_grid) text += ", --plant-grid " + std::to_string(*options.plant_grid);
    if (options.d1_true_s) text += ", --d1-true " + compact_number(*options.d1_true_s, 9);
    if (options.d2_true_s) text += ", --d2-true " + compact_number(*options.d2_true_s, 9);
    if (options.t_end_s) text += ", --t-end " + compact_number(*options.t_end_s, 9);
    if (options.u0) text += ", --u0 '" + echoed(options.u0->text) + "'";
    if (options.v0) text += ", --v0 '" + echoed(options.v0->text) + "'";
    if (options.p0) text += ", --p0 '" + echoed(options.p0->text) + "'";
    if (options.faults) text += ", --faults '" + echoed(options.faults->text) + "'";
    if (options.noise_sigma) text.append(", --noise ").append(compact_number(*options.noise_sigma, 9));
    if (options.seed) text.append(", --seed ").append(std::to_string(*options.seed));
    if (options.pil_command) text.append(", --pil '").append(echoed(*options.pil_command)).append("'");
    return text;
}

/// UsageError naming the option when the expression is not finite somewhere on [0, 1].
void check_finite_on_unit_interval(std::string_view option, const std::optional<InitialExpression>& given,
                                   const char* variable) {
    if (!given) return;
    constexpr int samples = 1000;
    for (int k = 0; k <= samples; ++k) {
        const double at = static_cast<double>(k) / samples;
        if (!std::isfinite(given->expression(at)))
            throw UsageError("option " + std::string(option) + ": value '" + echoed(given->text) + "': not finite at " +
                             variable + " = " + compact_number(at, 6) + " (needed on [0, 1])");
    }
}

}  // namespace

double default_t_end_s(pide::sim::Scenario scenario) {
    return scenario == pide::sim::Scenario::compensated ? 30.0 : 12.0;
}

int run_single(const Options& options, std::ostream& out) {
    const pide::gains::Config config = pide::gains::load_config(options.config);
    pide::gains::check_table_budget(config);  // first, as --verify and --sweep: it names the configuration's key
    pide::sim::RunSettings settings;
    settings.t_end_s = options.t_end_s.value_or(default_t_end_s(options.scenario));
    const double shortest = std::max(kShortestRun, 2.0 * config.period_s);
    if (settings.t_end_s < shortest)
        throw UsageError("option --t-end: value '" + compact_number(settings.t_end_s, 9) + "': a run needs at least " +
                         compact_number(shortest, 6) + " (two periods and two rows of field.csv)");
    check_finite_on_unit_interval("--u0", options.u0, "x");
    check_finite_on_unit_interval("--v0", options.v0, "s");
    check_finite_on_unit_interval("--p0", options.p0, "s");
    settings.d1_true_s = options.d1_true_s;
    settings.d2_true_s = options.d2_true_s;
    settings.plant_grid = options.plant_grid;
    const double d1 = options.d1_true_s.value_or(config.input_delay_s);
    const double d2 = options.d2_true_s.value_or(config.state_delay_s);
    if (options.u0) settings.initial.u0 = [e = options.u0->expression](double x) { return e(x); };
    if (options.v0)
        settings.initial.input_history = [e = options.v0->expression, d1](double tau) { return e(1.0 + tau / d1); };
    if (options.p0)
        settings.initial.outlet_history = [e = options.p0->expression, d2](double tau) { return e(1.0 + tau / d2); };
    if (options.faults)
        settings.faults = resolve_faults(*options.faults, config.period_s, config.sensor_count, settings.t_end_s);
    if (options.noise_sigma) settings.noise = {*options.noise_sigma, options.seed.value_or(1)};
    settings.field_times = field_times_for(settings.t_end_s);
    settings.field_points = field_points;
    pide::sim::RunResult result;
    try {
        if (options.pil_command)
            result = pide::sim::run_pil(config, settings,
                                        {*options.pil_command, options.pil_timeout_s.value_or(kDefaultPilTimeout),
                                         options.cpu_hz.value_or(kDefaultCpuHz)});
        else
            result = pide::sim::run(config, options.scenario, settings);
    } catch (const std::invalid_argument& e) {
        throw UsageError("the simulator refused the run settings (" + given_run_settings(options) + "): " + e.what());
    }
    std::vector<std::string> notes;
    std::string caption = options.config.filename().string() + ", " + pide::sim::scenario_names(options.scenario).word +
                          ", plant D1 = " + compact_number(d1) + ", D2 = " + compact_number(d2) +
                          (options.faults ? ", with faults" : "") +
                          (options.pil_command ? ", on the target (PIL)" : "");
    if (options.noise_sigma) caption.append(", outlet noise ").append(compact_number(*options.noise_sigma));
    OutputSet files(options.out, &notes);
    print_notes(out, notes);
    const RunSummary summary = write_run_outputs(files.staging(), result, config.period_s, caption, options.scenario,
                                                 options.faults ? options.faults->text : std::string());
    files.commit();
    out << summary_text(summary);
    out << "wrote";
    for (const std::string& name : run_output_files()) out << " " << (options.out / name).string();
    out << "\n";
    if (!all_finite(result)) {
        out << "the run produced non-finite values\n";
        return exit_rejected;
    }
    if (summary.pil && !summary.pil->deadline_met) {
        out << "deadline missed: a step took " << compact_number(summary.pil->max_instructions, 9)
            << " instructions, the period has " << compact_number(summary.pil->budget_cycles, 9) << " cycles at "
            << compact_number(summary.pil->cpu_hz, 9) << " Hz\n";
        return exit_rejected;
    }
    return exit_ok;
}

int run_paper_mode(const Options& options, std::ostream& out) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> notes;
    OutputSet files(options.out, &notes);
    print_notes(out, notes);
    run_paper(resolve_configs_dir(options.configs_dir), files.staging(), out, options.out, 0, options.pil_images_dir);
    files.commit();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out << "wrote " << (options.out / "index.html").string() << " (" << paper_runs().size() << " runs, "
        << compact_number(seconds, 3) << " s)\n";
    return exit_ok;
}

int run_repair(const Options& options, std::ostream& out) {
    const std::vector<std::string> notes = repair_output_dir(options.out);
    for (const std::string& note : notes) out << "host_sim: repaired: " << note << "\n";
    if (notes.empty()) out << "host_sim: nothing to repair in " << options.out.string() << "\n";
    return exit_ok;
}

void print_notes(std::ostream& out, const std::vector<std::string>& notes) {
    for (const std::string& note : notes) out << "host_sim: recovered: " << note << "\n";
}

int run_verify(const Options& options, std::ostream& out) {
    const pide::gains::Config config = pide::gains::load_config(options.config);
    pide::sim::VerifySettings settings;
    settings.horizon_s = options.t_end_s;
    if (options.seed) settings.seed = *options.seed;
    settings.plant_grid = options.plant_grid;
    check_verify_horizon(config, settings, "--t-end");
    pide::sim::VerifyResult result;
    try {
        result = pide::sim::verify(config, settings);
    } catch (const std::invalid_argument& e) {
        throw UsageError("the simulator refused the verification (--config " + echoed(options.config.string()) +
                         (options.plant_grid ? ", --plant-grid " + std::to_string(*options.plant_grid) : "") +
                         "): " + e.what());
    }
    out << "growth_per_unit_time = " << compact_number(result.growth_per_unit_time, 6) << "\n";
    out << "accept_below = " << compact_number(1.0 - settings.margin, 6) << "\n";
    out << "simulated_s = " << compact_number(result.simulated_s, 6) << "\n";
    out << "window_s = " << compact_number(result.window_s, 6) << "\n";
    out << "windows = " << result.window_growth.size() << "\n";
    out << "window_growth =";
    for (double g : result.window_growth) out << " " << compact_number(g, 4);
    out << "\n";
    out << "plant_grid = " << result.plant_grid << "\n";
    if (result.saturation_removed) out << saturation_note(config) << "\n";
    if (!result.plant_period_on_grid) out << "plant_sampling = nearest plant step (the period is not on the grid)\n";
    out << "verdict_reason = " << result.reason << "\n";
    switch (result.verdict) {
    case pide::sim::Verdict::accepted: out << "accepted\n"; return exit_ok;
    case pide::sim::Verdict::rejected:
        out << "rejected: the sampled closed loop is not stable with margin\n";
        return exit_rejected;
    case pide::sim::Verdict::inconclusive:
        out << "inconclusive: the power iteration has not converged over the horizon\n";
        return exit_inconclusive;
    }
    return exit_failure;
}

std::string saturation_note(const pide::gains::Config& config) {
    const auto [lo, hi] = config.saturation.value_or(std::pair{0.0, 0.0});
    return "saturation = not applied: the verdict is on the linear loop (the configuration's limits " +
           compact_number(lo, 6) + ", " + compact_number(hi, 6) +
           " removed; the saturated loop is the same while U stays within them)";
}

void check_verify_horizon(const pide::gains::Config& config, const pide::sim::VerifySettings& settings,
                          std::string_view option) {
    if (!settings.horizon_s) return;
    const double minimum = pide::sim::minimum_horizon_s(config, settings);
    if (*settings.horizon_s < minimum * (1.0 - 1e-12))
        throw UsageError("option " + std::string(option) + ": value '" + compact_number(*settings.horizon_s, 9) +
                         "': below the verification's minimum horizon " + compact_number(minimum, 6) + " for " +
                         config.source_path + " (3 t_F = 3 (1 + D1 + D2) and " +
                         std::to_string(pide::sim::kMinWindows) + " windows of " + compact_number(settings.window_s) +
                         ")");
}

}  // namespace pide::host_sim
