#include <algorithm>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "pide/host_sim/app.hpp"
#include "pide/host_sim/modes.hpp"
#include "pide/host_sim/output_set.hpp"
#include "pide/host_sim/sweep_outputs.hpp"
#include "pide/gains/atomic_file.hpp"
#include "pide/gains/config.hpp"
#include "pide/gains/observer_grid.hpp"
#include "pide/gains/table_budget.hpp"
#include "pide/plot/text_format.hpp"
#include "pide/sim/sweep.hpp"
#include "pide/sim/verify.hpp"

namespace pide::host_sim {

using pide::plot::compact_number;

namespace {

/// sweep.csv, sweep.svg, sweep_<n>.svg: the files of any sweep (sweep_outputs.hpp).
bool is_sweep_file(const std::string& name) {
    if (name == "sweep.csv" || name == "sweep.svg") return true;
    constexpr std::string_view prefix = "sweep_", suffix = ".svg";
    if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix))
        return false;
    const std::string_view number =
        std::string_view(name).substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    return std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

std::vector<double> default_sweep_offsets_s() { return parse_range("--d1-offsets", "-0.2:0.2:5"); }

int run_sweep(const Options& options, std::ostream& out) {
    const pide::gains::Config config = pide::gains::load_config(options.config);
    pide::sim::SweepSettings settings;
    settings.d1_offsets_s = options.d1_offsets_s.empty() ? default_sweep_offsets_s() : options.d1_offsets_s;
    settings.d2_offsets_s = options.d2_offsets_s.empty() ? default_sweep_offsets_s() : options.d2_offsets_s;
    settings.periods_s = options.periods_s;
    settings.t_end_s = options.t_end_s;
    if (options.seed) settings.seed = *options.seed;
    pide::sim::VerifySettings horizon;
    horizon.horizon_s = options.t_end_s;
    for (double period : settings.periods_s.empty() ? std::vector<double>{config.period_s} : settings.periods_s) {
        if (config.feedback == pide::Feedback::outlet && !settings.periods_s.empty())
            if (const std::string problem =
                    pide::gains::observer_grid_problem(period, config.input_delay_s, config.state_delay_s);
                !problem.empty())
                throw UsageError("option --periods: value '" + compact_number(period, 9) + "': " + config.source_path +
                                 " has feedback = outlet, and at this period " + problem);
        pide::gains::Config at_period = config;
        at_period.period_s = period;
        check_verify_horizon(at_period, horizon, "--t-end");
        if (settings.periods_s.empty()) continue;
        const std::optional<pide::gains::TableSizes> sizes = pide::gains::table_sizes(at_period);
        if (!sizes || sizes->bytes() > at_period.max_table_bytes)
            throw UsageError("option --periods: value '" + compact_number(period, 9) + "': the gain tables at this " +
                             "period would take " + (sizes ? std::to_string(sizes->bytes()) : "too many") +
                             " bytes, more than max_table_bytes = " + std::to_string(at_period.max_table_bytes) +
                             " of " + config.source_path);
    }
    pide::sim::SweepResult result;
    try {
        result = pide::sim::sweep(config, settings);
    } catch (const std::invalid_argument& e) {
        throw UsageError("the simulator refused the sweep (--config " + echoed(options.config.string()) +
                         "): " + e.what());
    }

    const double accept_below = 1.0 - pide::sim::VerifySettings{}.margin;
    std::vector<std::string> notes;
    OutputSet files(options.out, &notes);
    print_notes(out, notes);
    files.claim(is_sweep_file);
    pide::gains::write_file_atomic(files.staging() / "sweep.csv", sweep_csv(result));
    const std::vector<SweepPlot> plots = sweep_plots(result, options.config.filename().string(), accept_below);
    for (const SweepPlot& plot : plots) pide::gains::write_file_atomic(files.staging() / plot.file, plot.svg);
    files.commit();
    if (result.saturation_removed) out << saturation_note(config) << "\n";
    out << "period d1_offset d2_offset growth verdict\n";
    for (const auto& p : result.points) {
        out << compact_number(p.period_s) << " " << compact_number(p.d1_offset_s) << " "
            << compact_number(p.d2_offset_s) << " " << compact_number(p.growth_per_unit_time, 5) << " "
            << pide::sim::verdict_name(p.verdict) << "\n";
    }
    out << "wrote " << (options.out / "sweep.csv").string();
    for (const SweepPlot& plot : plots) out << " " << (options.out / plot.file).string();
    out << "\n";
    return exit_ok;
}

}  // namespace pide::host_sim
