#include "pide/host_sim/paper_experiments.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <utility>
#include <ostream>

#include "pide/host_sim/index_page.hpp"
#include "pide/host_sim/outlet_section.hpp"
#include "pide/host_sim/parallel_map.hpp"
#include "pide/host_sim/paper_figures.hpp"
#include "pide/host_sim/run_outputs.hpp"
#include "pide/host_sim/run_plots.hpp"
#include "pide/host_sim/options.hpp"
#include "pide/host_sim/target_section.hpp"
#include "pide/gains/atomic_file.hpp"
#include "pide/gains/config.hpp"
#include "pide/plot/text_format.hpp"
#include "pide/sim/run.hpp"

namespace pide::host_sim {

namespace {

using pide::plot::compact_number;
using pide::sim::Scenario;

constexpr const char* case_i = "paper_case_i.conf";
constexpr const char* case_ii = "paper_case_ii.conf";
constexpr const char* case_i_outlet = "paper_case_i_outlet.conf";
constexpr const char* case_ii_outlet = "paper_case_ii_outlet.conf";

std::string settings_text(const pide::gains::Config& config, const PaperRun& run, std::size_t plant_grid) {
    std::string text =
        "design D1 = " + compact_number(config.input_delay_s) + ", D2 = " + compact_number(config.state_delay_s);
    if (run.delay_offset_s != 0.0) {
        text += "; plant D1 = " + compact_number(config.input_delay_s + run.delay_offset_s) +
                ", D2 = " + compact_number(config.state_delay_s + run.delay_offset_s);
    }
    text += "; T = " + compact_number(config.period_s) + ", ";
    text += config.feedback == pide::Feedback::outlet ? std::string("the outlet sensor only")
                                                      : std::to_string(config.sensor_count) + " sensors";
    if (run.noise_sigma > 0.0) text.append(", noise sigma = ").append(compact_number(run.noise_sigma)).append(" on y");
    text.append(", plant grid ")
        .append(std::to_string(plant_grid))
        .append(", t_end = ")
        .append(compact_number(run.t_end_s));
    return text;
}

/// A link from the page in out_dir to path: relative when both resolve, else the absolute path.
std::string page_relative(const std::filesystem::path& path, const std::filesystem::path& out_dir) {
    std::error_code error;
    const auto from = std::filesystem::weakly_canonical(std::filesystem::absolute(out_dir), error);
    const auto to = std::filesystem::weakly_canonical(std::filesystem::absolute(path), error);
    if (error) return path.generic_string();
    const std::filesystem::path relative = to.lexically_relative(from);
    return relative.empty() ? to.generic_string() : relative.generic_string();
}

}  // namespace

const std::vector<PaperRun>& paper_runs() {
    static const std::vector<PaperRun> runs{
        {"case_i_open", case_i, Scenario::open, 12.0, 0.0, "case (i) D1=1, D2=2, open loop"},
        {"case_ii_open", case_ii, Scenario::open, 12.0, 0.0, "case (ii) D1=2, D2=1, open loop"},
        {"case_i_nominal", case_i, Scenario::nominal, 12.0, 0.0, "case (i), nominal law (delays uncompensated)"},
        {"case_ii_nominal", case_ii, Scenario::nominal, 12.0, 0.0, "case (ii), nominal law (delays uncompensated)"},
        {"case_i_compensated", case_i, Scenario::compensated, 30.0, 0.0, "case (i) D1=1, D2=2, compensated"},
        {"case_ii_compensated", case_ii, Scenario::compensated, 30.0, 0.0, "case (ii) D1=2, D2=1, compensated"},
        {"case_i_delays_underestimated", case_i, Scenario::compensated, 30.0, 0.1,
         "case (i), delays underestimated by 0.1"},
        {"case_i_delays_overestimated", case_i, Scenario::compensated, 30.0, -0.1,
         "case (i), delays overestimated by 0.1"},
        {"case_i_outlet", case_i_outlet, Scenario::compensated, 30.0, 0.0, "case (i) D1=1, D2=2, outlet sensor only"},
        {"case_ii_outlet", case_ii_outlet, Scenario::compensated, 30.0, 0.0,
         "case (ii) D1=2, D2=1, outlet sensor only"},
        {"case_i_outlet_noise", case_i_outlet, Scenario::compensated, 30.0, 0.0,
         "case (i), outlet sensor only, noise sigma = 0.001 on y", kPaperOutletNoise},
    };
    return runs;
}

std::filesystem::path installed_configs_dir() {
    std::error_code error;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error || executable.empty()) return {};
    return (executable.parent_path().parent_path() / "share" / "pide" / "configs").lexically_normal();
}

std::filesystem::path resolve_configs_dir(const std::optional<std::filesystem::path>& given) {
    if (given) return *given;
    const auto complete = [](const std::filesystem::path& dir) {
        if (dir.empty()) return false;
        for (const char* name : {case_i, case_ii, case_i_outlet, case_ii_outlet})
            if (!std::filesystem::exists(dir / name)) return false;
        return true;
    };
    const std::filesystem::path local = "configs";
    if (complete(local)) return local;
    const std::filesystem::path installed = installed_configs_dir();
    if (complete(installed)) return installed;
    throw UsageError(
        std::string("option '--paper': neither ./configs nor ") +
        (installed.empty() ? std::string("an installed share/pide/configs") : "'" + installed.string() + "'") +
        " holds all of " + case_i + ", " + case_ii + ", " + case_i_outlet + ", " + case_ii_outlet +
        "; give the folder with --configs DIR");
}

namespace {

using ConfigsByFile = std::map<std::string, pide::gains::Config>;

ConfigsByFile load_paper_configs(const std::filesystem::path& configs_dir) {
    ConfigsByFile configs;
    for (const PaperRun& run : paper_runs())
        if (!configs.count(run.config_file))
            configs.emplace(run.config_file, pide::gains::load_config(configs_dir / run.config_file));
    return configs;
}

struct FinishedRun {
    IndexRun index;
    pide::sim::RunResult result;
    double seconds;
};

/// One run of the set into out_dir/run.folder, timed.
FinishedRun simulate_paper_run(const PaperRun& run, const pide::gains::Config& config,
                               const std::filesystem::path& out_dir) {
    const auto start = std::chrono::steady_clock::now();
    pide::sim::RunSettings settings;
    settings.t_end_s = run.t_end_s;
    if (run.delay_offset_s != 0.0) {
        settings.d1_true_s = config.input_delay_s + run.delay_offset_s;
        settings.d2_true_s = config.state_delay_s + run.delay_offset_s;
    }
    settings.noise = {run.noise_sigma, 1};
    settings.field_times = field_times_for(run.t_end_s);
    settings.field_points = field_points;
    pide::sim::RunResult result = pide::sim::run(config, run.scenario, settings);
    const RunSummary summary =
        write_run_outputs(out_dir / run.folder, result, config.period_s, run.caption, run.scenario);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    IndexRun index{run.folder, run.caption, settings_text(config, run, result.plant_grid), summary,
                   run.scenario == Scenario::compensated};
    return FinishedRun{std::move(index), std::move(result), seconds};
}

void report_paper_run(std::ostream& progress, std::size_t k, const FinishedRun& done) {
    const PaperRun& run = paper_runs()[k];
    const RunSummary& summary = done.index.summary;
    progress << "[" << k + 1 << "/" << paper_runs().size() << "] " << run.folder << ": "
             << pide::sim::scenario_names(run.scenario).description << ", t_end = " << run.t_end_s << " ... "
             << compact_number(done.seconds, 3) << " s; peak ||u|| = " << compact_number(summary.peak_norm)
             << ", after t_F " << compact_number(summary.after_tf_norm)
             << ", at t = " << compact_number(summary.end_time_s) << " " << compact_number(summary.end_norm) << "\n"
             << std::flush;
}

/// The runs' indices, longest expected first: simulated time, three times for outlet
/// feedback (its reference observer).
std::vector<std::size_t> longest_first(const ConfigsByFile& configs) {
    const auto& runs = paper_runs();
    auto expected_cost = [&](std::size_t k) {
        const bool outlet = configs.at(runs[k].config_file).feedback == pide::Feedback::outlet;
        return runs[k].t_end_s * (outlet ? 3.0 : 1.0);
    };
    std::vector<std::size_t> start_order(runs.size());
    for (std::size_t k = 0; k < runs.size(); ++k) start_order[k] = k;
    std::stable_sort(start_order.begin(), start_order.end(),
                     [&](std::size_t a, std::size_t b) { return expected_cost(a) > expected_cost(b); });
    return start_order;
}

std::string paper_intro(const pide::gains::Config& c1) {
    return "Plant u_t = -u_x + c(x) u(1,t-D2) + int_x^1 f(x,y) u(y,t) dy, u(0,t) = U(t-D1), with c(x) = " + c1.c_text +
           ", f(x,y) = " + c1.f_text +
           ", u0 = sin(2 pi x), v0 = 0.02 sin(pi s), p0 = cos(3 pi s/2). Controller: "
           "period T = " +
           compact_number(c1.period_s) + " s, " + std::to_string(c1.sensor_count) +
           " point sensors, the firmware controller with tables solved from the case's configuration. With exact "
           "delays the compensated loop reaches zero at t_F = 1 + D1 + D2 up to the sampling residual. Units: t and "
           "the delays in s; x, u, U and the kernels are dimensionless ([-] on the axes). The section \"Outlet "
           "sensor only\" closes the loop from y = u(1,t) alone (feedback = outlet).";
}

std::vector<IndexLinkGroup> paper_sources(const std::filesystem::path& configs_dir,
                                          const std::filesystem::path& page_dir) {
    std::vector<IndexLinkGroup> groups;
    IndexLinkGroup sources{"Configurations", {}};
    for (const char* name : {case_i, case_ii, case_i_outlet, case_ii_outlet})
        sources.links.push_back({page_relative(configs_dir / name, page_dir), name});
    groups.push_back(std::move(sources));
    if (std::filesystem::is_directory(page_dir / "gains"))
        groups.push_back({"Gain tables", {{"gains/", "gains/"}, {"#gains", "their plots"}}});
    else
        groups.push_back({"Gain plots", {{"#gains", "gains"}}});
    return groups;
}

}  // namespace

void run_paper(const std::filesystem::path& configs_dir, const std::filesystem::path& out_dir, std::ostream& progress,
               const std::filesystem::path& page_dir, std::size_t workers,
               const std::optional<std::filesystem::path>& pil_images) {
    const ConfigsByFile configs = load_paper_configs(configs_dir);
    // Each run is independent (its own folder); they run in parallel and are
    // collected, reported and indexed in the list's order.
    const auto& runs = paper_runs();
    std::vector<FinishedRun> finished = parallel_map<FinishedRun>(
        runs.size(), workers,
        [&](std::size_t k) { return simulate_paper_run(runs[k], configs.at(runs[k].config_file), out_dir); },
        [&](std::size_t k, const FinishedRun& done) { report_paper_run(progress, k, done); }, longest_first(configs));
    IndexPage page;
    std::map<std::string, pide::sim::RunResult> results;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        page.runs.push_back(std::move(finished[k].index));
        results.emplace(runs[k].folder, std::move(finished[k].result));
    }

    page.comparisons = write_comparison_figures(out_dir, results);
    page.sections.push_back(write_outlet_section(out_dir, results, kPaperOutletNoise));
    page.sections.push_back(write_target_section(out_dir, results, configs, pil_images));
    progress << "on the target: "
             << (page.sections.back().text.rfind("Skipped", 0) == 0 ? page.sections.back().text
                                                                    : std::string("PIL runs done"))
             << "\n";
    page.sections.push_back(
        write_gains_section(out_dir,
                            {{"case_i", "paper_case_i", "case (i) D1=1, D2=2", &configs.at(case_i)},
                             {"case_ii", "paper_case_ii", "case (ii) D1=2, D2=1", &configs.at(case_ii)}},
                            page_dir));
    page.intro = paper_intro(configs.at(case_i));
    page.sources = paper_sources(configs_dir, page_dir);
    pide::gains::write_file_atomic(out_dir / "index.html", index_html(page));
}

}  // namespace pide::host_sim
