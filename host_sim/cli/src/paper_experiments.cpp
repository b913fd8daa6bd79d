#include "pide/cli/paper_experiments.hpp"

#include <chrono>
#include <map>
#include <utility>
#include <ostream>

#include "pide/cli/index_page.hpp"
#include "pide/cli/run_outputs.hpp"
#include "pide/cli/run_plots.hpp"
#include "pide/gains/atomic_file.hpp"
#include "pide/gains/config.hpp"
#include "pide/plot/line_chart.hpp"
#include "pide/plot/text_format.hpp"
#include "pide/sim/run.hpp"

#ifndef PIDE_SOURCE_CONFIGS_DIR
#define PIDE_SOURCE_CONFIGS_DIR "configs"
#endif

namespace pide::cli {

namespace {

using pide::plot::compact_number;
using pide::sim::Scenario;

constexpr const char* case_i = "paper_case_i.conf";
constexpr const char* case_ii = "paper_case_ii.conf";

std::string settings_text(const pide::gains::Config& config, const PaperRun& run, std::size_t plant_grid) {
    std::string text = "design D1 = " + compact_number(config.input_delay_s) +
                       ", D2 = " + compact_number(config.state_delay_s);
    if (run.delay_offset_s != 0.0) {
        text += "; plant D1 = " + compact_number(config.input_delay_s + run.delay_offset_s) +
                ", D2 = " + compact_number(config.state_delay_s + run.delay_offset_s);
    }
    text += "; T = " + compact_number(config.period_s) + ", " + std::to_string(config.sensor_count) +
            " sensors, plant grid " + std::to_string(plant_grid) + ", t_end = " + compact_number(run.t_end_s);
    return text;
}

pide::plot::LineChart comparison(const std::string& title, pide::plot::Scale scale, const std::string& y_label) {
    pide::plot::LineChart chart;
    chart.title = title;
    chart.x_label = std::string("t");  // moved in: GCC 12 -O3 reports a false -Wrestrict for = "t" here
    chart.y_label = y_label;
    chart.y_scale = scale;
    chart.max_log_decades = 20.0;
    chart.width_px = 900.0;
    return chart;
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
    };
    return runs;
}

std::filesystem::path resolve_configs_dir(const std::optional<std::filesystem::path>& given) {
    if (given) return *given;
    const std::filesystem::path local = "configs";
    if (std::filesystem::exists(local / case_i) && std::filesystem::exists(local / case_ii)) return local;
    return PIDE_SOURCE_CONFIGS_DIR;
}

void run_paper(const std::filesystem::path& configs_dir, const std::filesystem::path& out_dir,
               std::ostream& progress) {
    std::map<std::string, pide::gains::Config> configs;
    for (const char* name : {case_i, case_ii}) configs.emplace(name, pide::gains::load_config(configs_dir / name));

    std::vector<IndexRun> index_runs;
    std::map<std::string, pide::sim::RunResult> results;
    const auto& runs = paper_runs();
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const PaperRun& run = runs[k];
        const pide::gains::Config& config = configs.at(run.config_file);
        progress << "[" << k + 1 << "/" << runs.size() << "] " << run.folder << ": " << pide::sim::scenario_names(run.scenario).description
                 << ", t_end = " << run.t_end_s << " ..." << std::flush;
        const auto start = std::chrono::steady_clock::now();
        pide::sim::RunSettings settings;
        settings.t_end_s = run.t_end_s;
        if (run.delay_offset_s != 0.0) {
            settings.d1_true_s = config.input_delay_s + run.delay_offset_s;
            settings.d2_true_s = config.state_delay_s + run.delay_offset_s;
        }
        settings.field_times = field_times_for(run.t_end_s);
        settings.field_points = field_points;
        pide::sim::RunResult result = pide::sim::run(config, run.scenario, settings);
        const RunSummary summary = write_run_outputs(out_dir / run.folder, result, config.period_s, run.caption);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress << " " << compact_number(seconds, 3) << " s; peak ||u|| = " << compact_number(summary.peak_norm)
                 << ", after t_F " << compact_number(summary.after_tf_norm) << ", at t = "
                 << compact_number(summary.end_time_s) << " " << compact_number(summary.end_norm) << "\n";
        index_runs.push_back({run.folder, run.caption, settings_text(config, run, result.plant_grid), summary});
        results.emplace(run.folder, std::move(result));
    }

    using pide::plot::Scale;
    auto open_nominal = comparison("||u(t)||: open loop and the nominal (delay-free) law", Scale::log10, "||u(t)||");
    const std::pair<const char*, const char*> open_nominal_runs[] = {{"case_i_open", "case (i), open loop"},
                                                                     {"case_ii_open", "case (ii), open loop"},
                                                                     {"case_i_nominal", "case (i), nominal law"},
                                                                     {"case_ii_nominal", "case (ii), nominal law"}};
    for (const auto& [folder, label] : open_nominal_runs) {
        open_nominal.series.push_back(norm_series(results.at(folder), label));
    }
    open_nominal.markers.push_back(finite_time_marker(results.at("case_i_open").finite_time_s));
    auto compensated = comparison("||u(t)|| with delay compensation", Scale::log10, "||u(t)||");
    auto inputs = comparison("U(t) with delay compensation", Scale::linear, "U(t)");
    inputs.x_range = pide::plot::Range{0.0, 12.0};
    const std::pair<const char*, const char*> compensated_runs[] = {{"case_i_compensated", "case (i) D1=1, D2=2"},
                                                                    {"case_ii_compensated", "case (ii) D1=2, D2=1"}};
    for (const auto& [folder, label] : compensated_runs) {
        compensated.series.push_back(norm_series(results.at(folder), label));
        inputs.series.push_back(input_series(results.at(folder), label));
    }
    compensated.markers.push_back(finite_time_marker(results.at("case_i_compensated").finite_time_s));
    inputs.markers.push_back(finite_time_marker(results.at("case_i_compensated").finite_time_s));
    auto mismatch = comparison("||u(t)||, case (i) with delay mismatch", Scale::log10, "||u(t)||");
    const std::pair<const char*, const char*> mismatch_runs[] = {
        {"case_i_compensated", "exact delays"},
        {"case_i_delays_underestimated", "plant delays +0.1"},
        {"case_i_delays_overestimated", "plant delays -0.1"}};
    for (const auto& [folder, label] : mismatch_runs) {
        mismatch.series.push_back(norm_series(results.at(folder), label));
    }
    mismatch.markers.push_back(finite_time_marker(results.at("case_i_compensated").finite_time_s));

    using pide::gains::write_file_atomic;
    write_file_atomic(out_dir / "open_vs_nominal.svg", pide::plot::render_line_chart(open_nominal));
    write_file_atomic(out_dir / "compensated_norms.svg", pide::plot::render_line_chart(compensated));
    write_file_atomic(out_dir / "compensated_inputs.svg", pide::plot::render_line_chart(inputs));
    write_file_atomic(out_dir / "mismatch_norms.svg", pide::plot::render_line_chart(mismatch));

    const pide::gains::Config& c1 = configs.at(case_i);
    const std::string intro =
        "Plant u_t = -u_x + c(x) u(1,t-D2) + int_x^1 f(x,y) u(y,t) dy, u(0,t) = U(t-D1), with c(x) = " + c1.c_text +
        ", f(x,y) = " + c1.f_text + ", u0 = sin(2 pi x), v0 = 0.02 sin(pi s), p0 = cos(3 pi s/2). Controller: "
        "period T = " + compact_number(c1.period_s) + ", " + std::to_string(c1.sensor_count) +
        " point sensors, the firmware controller with tables solved from " + (configs_dir / case_i).string() +
        " and " + (configs_dir / case_ii).string() +
        ". With exact delays the compensated loop reaches zero at t_F = 1 + D1 + D2 up to the sampling residual.";
    const std::vector<IndexFigure> figures{
        {"open_vs_nominal.svg", "Open loop and the nominal law diverge; the nominal law faster (as in the paper)."},
        {"compensated_norms.svg", "||u(t)|| with delay compensation, both delay cases (t_F = 4 for both)."},
        {"compensated_inputs.svg", "The boundary input U(t) with delay compensation, both cases."},
        {"mismatch_norms.svg", "Case (i): exact delays, and both delays under- or over-estimated by 0.1."},
    };
    write_file_atomic(out_dir / "index.html", index_html(intro, index_runs, figures));
}

}  // namespace pide::cli
