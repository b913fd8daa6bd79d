#include "pide/host_sim/paper_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "pide/host_sim/run_plots.hpp"
#include "pide/gains/atomic_file.hpp"
#include "pide/gains/generate.hpp"
#include "pide/layout.hpp"
#include "pide/plot/line_chart.hpp"
#include "pide/plot/surface_chart.hpp"
#include "pide/plot/text_format.hpp"

namespace pide::host_sim {

namespace {

using pide::gains::write_file_atomic;
using pide::plot::compact_number;
using pide::plot::LineChart;
using pide::plot::Scale;

constexpr std::size_t kSurfaceIntervals = 40;  // as gains_gen's J.csv and K.csv

using RunList = std::vector<std::pair<const char*, const char*>>;  // folder, label

void add_series(LineChart& chart, const std::map<std::string, pide::sim::RunResult>& results, const RunList& runs,
                pide::plot::Series (*series_of)(const pide::sim::RunResult&, const std::string&)) {
    for (const auto& [folder, label] : runs) {
        pide::plot::Series s = series_of(results.at(folder), label);
        pide::plot::apply_series_style(s, chart.series.size());
        chart.series.push_back(std::move(s));
    }
}

/// The time window of a comparison: the widest plot_window_end_s of its runs (each at least to
/// at_least_s), the runs' windows in their titles.
double comparison_window_s(const std::map<std::string, pide::sim::RunResult>& results, const RunList& runs,
                           double at_least_s) {
    double end = 0.0;
    for (const auto& [folder, label] : runs) end = std::max(end, plot_window_end_s(results.at(folder), at_least_s));
    return end;
}

pide::plot::Series table_series(const std::vector<double>& values, const std::string& label,
                                double (*position)(std::size_t, const pide::gains::Config&),
                                const pide::gains::Config& config) {
    pide::plot::Series s;
    s.label = label;
    for (std::size_t m = 0; m < values.size(); ++m) {
        s.x.push_back(position(m, config));
        s.y.push_back(values[m]);
    }
    return s;
}

double j1_position(std::size_t i, const pide::gains::Config& c) {
    return pide::layout::spatial_node_position(i, c.sensor_count, c.reconstruction_factor());
}
// The lag tables by lag in seconds, as G1.csv and J0.csv (column lag): 0 ... D2 and 0 ... D1.
double g1_lag_s(std::size_t m, const pide::gains::Config& c) {
    return pide::layout::lag_s(m, pide::layout::delay_grid(c.state_delay_s, c.period_s), c.period_s);
}
double j0_lag_s(std::size_t m, const pide::gains::Config& c) {
    return pide::layout::lag_s(m, pide::layout::delay_grid(c.input_delay_s, c.period_s), c.period_s);
}

pide::plot::SurfaceChart kernel_surface(const std::string& title, const std::string& h_label,
                                        const std::string& v_label, const std::string& value_label) {
    pide::plot::SurfaceChart chart;
    chart.title = title;
    chart.horizontal_label = h_label;
    chart.vertical_label = v_label;
    chart.value_label = value_label;
    chart.box_h = 1.2;
    chart.box_v = 1.2;
    chart.box_z = 0.9;
    chart.azimuth_deg = 35.0;
    chart.max_cells_horizontal = kSurfaceIntervals + 1;
    chart.max_cells_vertical = kSurfaceIntervals + 1;
    for (std::size_t i = 0; i <= kSurfaceIntervals; ++i) {
        const double node = static_cast<double>(i) / static_cast<double>(kSurfaceIntervals);
        chart.field.horizontal.push_back(node);
        chart.field.vertical.push_back(node);
    }
    return chart;
}

}  // namespace

LineChart comparison_chart(const std::string& title, Scale scale, const std::string& y_label) {
    LineChart chart;
    chart.title = title;
    chart.x_label = time_label;
    chart.y_label = y_label;
    chart.y_scale = scale;
    chart.max_log_decades = 20.0;
    return chart;
}

std::vector<IndexFigure> write_comparison_figures(const std::filesystem::path& out_dir,
                                                  const std::map<std::string, pide::sim::RunResult>& results) {
    const double t_f = results.at("case_i_compensated").finite_time_s;
    const pide::sim::RunResult& reference_run = results.at("case_i_compensated");

    LineChart open_nominal =
        comparison_chart("||u(t)||: open loop and the nominal (delay-free) law", Scale::log10, norm_label);
    add_series(open_nominal, results,
               {{"case_i_open", "case (i), open loop"},
                {"case_ii_open", "case (ii), open loop"},
                {"case_i_nominal", "case (i), nominal law"},
                {"case_ii_nominal", "case (ii), nominal law"}},
               norm_series);

    const RunList compensated_runs{{"case_i_compensated", "case (i) D1=1, D2=2"},
                                   {"case_ii_compensated", "case (ii) D1=2, D2=1"}};
    const double compensated_end = comparison_window_s(results, compensated_runs, t_f + 1.0);
    const std::string compensated_span = window_text(reference_run, compensated_end);
    LineChart compensated =
        comparison_chart("||u(t)|| with delay compensation" + compensated_span, Scale::log10, norm_label);
    compensated.x_range = pide::plot::Range{0.0, compensated_end};
    add_series(compensated, results, compensated_runs, norm_series);
    compensated.markers.push_back(finite_time_marker(t_f));
    LineChart inputs = comparison_chart("U(t) with delay compensation" + compensated_span, Scale::linear, input_label);
    inputs.x_range = pide::plot::Range{0.0, compensated_end};
    add_series(inputs, results, compensated_runs, input_series);
    inputs.markers.push_back(finite_time_marker(t_f));

    const RunList mismatch_runs{{"case_i_compensated", "exact delays"},
                                {"case_i_delays_underestimated", "plant delays +0.1"},
                                {"case_i_delays_overestimated", "plant delays -0.1"}};
    const double mismatch_end = comparison_window_s(results, mismatch_runs, t_f + 1.0);
    const std::string mismatch_span = window_text(reference_run, mismatch_end);
    LineChart mismatch =
        comparison_chart("||u(t)||, case (i) with delay mismatch" + mismatch_span, Scale::log10, norm_label);
    mismatch.x_range = pide::plot::Range{0.0, mismatch_end};
    add_series(mismatch, results, mismatch_runs, norm_series);
    mismatch.markers.push_back(finite_time_marker(t_f));
    LineChart mismatch_inputs =
        comparison_chart("U(t), case (i) with delay mismatch" + mismatch_span, Scale::linear, input_label);
    mismatch_inputs.x_range = pide::plot::Range{0.0, mismatch_end};
    add_series(mismatch_inputs, results, mismatch_runs, input_series);
    mismatch_inputs.markers.push_back(finite_time_marker(t_f));
    const std::string window = compact_number(compensated_end, 3);
    const std::string mismatch_window = compact_number(mismatch_end, 3);

    const std::vector<std::pair<IndexFigure, const LineChart*>> figures{
        {{"open_vs_nominal.svg", "Open loop and the nominal law diverge; the nominal law faster (as in the paper)."},
         &open_nominal},
        {{"compensated_norms.svg", "||u(t)|| with delay compensation, both delay cases (t_F = 4 for both)."},
         &compensated},
        {{"compensated_inputs.svg",
          "The boundary input U(t) with delay compensation, both cases, first " + window + " s."},
         &inputs},
        {{"mismatch_norms.svg", "Case (i): exact delays, and both delays under- or over-estimated by 0.1."}, &mismatch},
        {{"mismatch_inputs.svg",
          "Case (i): the input U(t) with exact and mismatched delays, first " + mismatch_window + " s."},
         &mismatch_inputs},
    };
    std::vector<IndexFigure> out;
    for (const auto& [figure, chart] : figures) {
        write_file_atomic(out_dir / figure.file, pide::plot::render_line_chart(*chart));
        out.push_back(figure);
    }
    return out;
}

IndexSection write_gains_section(const std::filesystem::path& out_dir, const std::vector<GainsCase>& cases,
                                 const std::filesystem::path& page_dir) {
    IndexSection section;
    section.id = "gains";
    section.heading = "Gains";
    LineChart j1 = comparison_chart("J(1,y): weights of the sensor samples", Scale::linear, "J(1,y) [-]");
    LineChart g1 = comparison_chart("G(1, 1 - lag/D2): weights of the outlet history u(1, t - lag), lag \u2264 D2",
                                    Scale::linear, "G(1, 1 - lag/D2) [-]");
    LineChart j0 = comparison_chart("J(lag/D1, 0): weights of the input history U(t - lag), lag \u2264 D1",
                                    Scale::linear, "J(lag/D1, 0) [-]");
    j1.x_label = "y [-]";
    g1.x_label = "lag [s]";
    j0.x_label = "lag [s]";
    std::vector<std::string> grids;
    for (const GainsCase& c : cases) {
        const pide::gains::Generated generated = pide::gains::generate(*c.config);
        const auto& solution = generated.solve.solution;
        grids.push_back(c.caption + ": grid " + std::to_string(generated.solve.grid) + ", estimated table error " +
                        compact_number(generated.solve.error_estimate, 2));

        auto k = kernel_surface("K(x,y), " + c.caption + " (defined on x \u2264 y)", "x [-]", "y [-]", "K [-]");
        auto j = kernel_surface("J(s,y), " + c.caption, "s [-]", "y [-]", "J [-]");
        for (const double x : k.field.horizontal) {
            for (const double y : k.field.vertical) {
                k.field.values.push_back(y + 1e-12 >= x ? solution.k(x, std::max(x, y))
                                                        : std::numeric_limits<double>::quiet_NaN());
                j.field.values.push_back(solution.j(x, y));
            }
        }
        const std::string k_file = "gains_K_" + c.name + ".svg";
        const std::string j_file = "gains_J_" + c.name + ".svg";
        write_file_atomic(out_dir / k_file, pide::plot::render_surface(k));
        write_file_atomic(out_dir / j_file, pide::plot::render_surface(j));
        section.figures.push_back(
            {k_file, "K(x,y), " + c.caption +
                         ": the state-feedback kernel on 0 \u2264 x \u2264 y \u2264 1 (it does "
                         "not depend on D1, nor on D2 once D2 \u2265 1: the same in both cases)."});
        section.figures.push_back({j_file, "J(s,y), " + c.caption + ": the input-delay kernel; J(0,y) = K(0,y)."});

        for (auto [chart, values, position] :
             {std::tuple{&j1, &generated.tables.j1, &j1_position}, std::tuple{&g1, &generated.tables.g1, &g1_lag_s},
              std::tuple{&j0, &generated.tables.j0, &j0_lag_s}}) {
            pide::plot::Series s = table_series(*values, c.caption, position, *c.config);
            pide::plot::apply_series_style(s, chart->series.size());
            chart->series.push_back(std::move(s));
        }
    }
    for (const auto& [file, chart, caption] :
         {std::tuple{"gains_J1.svg", &j1, "J(1,y) at the table nodes (the header's j1), both cases."},
          std::tuple{"gains_G1.svg", &g1, "G(1, 1 - lag/D2) by lag in seconds (g1, as G1.csv), both cases."},
          std::tuple{"gains_J0.svg", &j0, "J(lag/D1, 0) by lag in seconds (j0, as J0.csv), both cases."}}) {
        write_file_atomic(out_dir / file, pide::plot::render_line_chart(*chart));
        section.figures.push_back({file, caption});
    }

    section.text = "The kernels of both cases, solved as gains_gen solves them (";
    for (std::size_t k = 0; k < grids.size(); ++k) section.text += (k == 0 ? "" : "; ") + grids[k];
    section.text += "). The controller uses the three tables J(1,y), G(1,y), J(s,0); K and J are shown on a " +
                    std::to_string(kSurfaceIntervals + 1) + " x " + std::to_string(kSurfaceIntervals + 1) +
                    " grid, as in K.csv and J.csv.";
    const std::filesystem::path gains_dir = page_dir / "gains";  // written beside the page, not with it
    if (std::filesystem::is_directory(gains_dir)) {
        section.text += " The tables as gains_gen writes them (the paper target):";
        section.links.push_back({"folder", {{"gains/", "gains/"}}});
        for (const GainsCase& c : cases) {
            IndexLinkGroup group{c.caption, {}};
            for (const std::string& file :
                 {c.header_name + ".hpp", c.name + ".json", c.name + "/J1.csv", c.name + "/G1.csv", c.name + "/J0.csv",
                  c.name + "/J.csv", c.name + "/K.csv"}) {
                if (std::filesystem::exists(gains_dir / file)) group.links.push_back({"gains/" + file, file});
            }
            if (!group.links.empty()) section.links.push_back(std::move(group));
        }
    } else {
        section.text +=
            " The table files (gains/: headers, J1.csv, G1.csv, J0.csv, J.csv, K.csv, reports) are "
            "written by the paper target's gains_gen runs; they are not in this folder.";
    }
    return section;
}

}  // namespace pide::host_sim
