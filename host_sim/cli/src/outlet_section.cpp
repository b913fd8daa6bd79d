#include "pide/host_sim/outlet_section.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "pide/host_sim/paper_figures.hpp"
#include "pide/host_sim/run_plots.hpp"
#include "pide/gains/atomic_file.hpp"
#include "pide/plot/line_chart.hpp"
#include "pide/plot/text_format.hpp"

namespace pide::host_sim {

namespace {

using pide::plot::compact_number;
using pide::plot::LineChart;
using pide::plot::Scale;
using pide::plot::Series;

constexpr const char* kNormLabel = "||u(t)||, ||e(t)|| [-] (L2 over x)";

LineChart chart(const std::string& title, Scale scale, const std::string& y_label, double finite_time_s) {
    LineChart c = comparison_chart(title, scale, y_label);
    c.markers.push_back({1.0, "t = 1", "#606060"});
    c.markers.push_back({1.0 + finite_time_s, "1 + t_F = " + compact_number(1.0 + finite_time_s, 4), "#b03030"});
    return c;
}

void add(LineChart& c, Series s) {
    pide::plot::apply_series_style(s, c.series.size());
    c.series.push_back(std::move(s));
}

/// A trace column (u_norm, e_norm) at the row nearest to t_s; NaN for an empty trace.
double value_near(const pide::sim::RunResult& result, double t_s, double pide::sim::TraceRow::*column) {
    double best = NAN, distance = INFINITY;
    for (const auto& row : result.trace)
        if (std::fabs(row.t_s - t_s) < distance) {
            distance = std::fabs(row.t_s - t_s);
            best = row.*column;
        }
    return best;
}

}  // namespace

double rms_norm_from(const pide::sim::RunResult& result, double from_s) {
    double sum = 0.0;
    std::size_t count = 0;
    for (const auto& row : result.trace)
        if (row.t_s >= from_s - 1e-9) {
            sum += row.u_norm * row.u_norm;
            ++count;
        }
    return count == 0 ? NAN : std::sqrt(sum / static_cast<double>(count));
}

namespace {

/// The three outlet runs of the paper set and what their charts share.
struct OutletRuns {
    const pide::sim::RunResult& one;    ///< case (i)
    const pide::sim::RunResult& two;    ///< case (ii)
    const pide::sim::RunResult& noisy;  ///< case (i) with outlet noise
    double t_f;
    std::string sigma;
    double loop_end;
    std::string loop_span;
};

OutletRuns outlet_runs(const std::map<std::string, pide::sim::RunResult>& results, double noise_sigma) {
    const pide::sim::RunResult& one = results.at("case_i_outlet");
    const pide::sim::RunResult& two = results.at("case_ii_outlet");
    const double t_f = one.finite_time_s;
    const double loop_end = std::max(plot_window_end_s(one, 2.0 + t_f), plot_window_end_s(two, 2.0 + t_f));
    return {one,
            two,
            results.at("case_i_outlet_noise"),
            t_f,
            compact_number(noise_sigma, 3),
            loop_end,
            window_text(one, loop_end)};
}

struct OutletCharts {
    LineChart norms, noise, inputs, versus;
};

OutletCharts outlet_charts(const OutletRuns& r, const std::map<std::string, pide::sim::RunResult>& results) {
    LineChart norms = chart("||u(t)|| and the observer error ||e(t)||, outlet sensor only" + r.loop_span, Scale::log10,
                            kNormLabel, r.t_f);
    norms.x_range = pide::plot::Range{0.0, r.loop_end};
    add(norms, norm_series(r.one, "case (i): ||u||"));
    add(norms, observer_error_series(r.one, "case (i): ||e||"));
    add(norms, norm_series(r.two, "case (ii): ||u||"));
    add(norms, observer_error_series(r.two, "case (ii): ||e||"));

    LineChart noise =
        chart("Case (i), outlet sensor only, noise sigma = " + r.sigma + " on y", Scale::log10, kNormLabel, r.t_f);
    add(noise, norm_series(r.noisy, "||u||, with noise"));
    add(noise, observer_error_series(r.noisy, "||e||, with noise"));
    add(noise, norm_series(r.one, "||u||, without noise"));

    LineChart inputs = chart("U(t), outlet sensor only" + r.loop_span, Scale::linear, input_label, r.t_f);
    inputs.x_range = pide::plot::Range{0.0, r.loop_end};
    add(inputs, input_series(r.one, "case (i)"));
    add(inputs, input_series(r.two, "case (ii)"));
    add(inputs, input_series(r.noisy, "case (i), noise sigma = " + r.sigma));

    LineChart versus =
        chart("||u(t)||: state feedback (101 sensors) against the outlet sensor only", Scale::log10, norm_label, r.t_f);
    versus.markers.insert(versus.markers.begin() + 1, finite_time_marker(r.t_f));
    versus.x_range = pide::plot::Range{0.0, r.loop_end};
    versus.title += r.loop_span;
    add(versus, norm_series(results.at("case_i_compensated"), "case (i), state feedback"));
    add(versus, norm_series(r.one, "case (i), outlet only"));
    add(versus, norm_series(results.at("case_ii_compensated"), "case (ii), state feedback"));
    add(versus, norm_series(r.two, "case (ii), outlet only"));
    return {std::move(norms), std::move(noise), std::move(inputs), std::move(versus)};
}

/// The section's paragraph: the law, the observer, and the figures read off the runs.
std::string outlet_text(const OutletRuns& r, double noise_sigma) {
    const double after = 1.0 + r.t_f + 0.05;
    const double rms_gain = rms_norm_from(r.noisy, 1.0 + r.t_f) / noise_sigma;
    constexpr auto e = &pide::sim::TraceRow::e_norm;
    constexpr auto u = &pide::sim::TraceRow::u_norm;
    const double e_ratio_i = value_near(r.one, 1.1, e) / value_near(r.one, 0.0, e);
    const double e_ratio_ii = value_near(r.two, 1.1, e) / value_near(r.two, 0.0, e);
    return "Output feedback (feedback = outlet): the firmware's outlet controller reads y(t) = u(1,t) alone; the "
           "observer "
           "uh_t = -uh_x + c(x) y(t-D2) + int_x^1 f uh dy + p(x) (y(t) - uh(1,t)), uh(0,t) = U(t-D1), p(x) = -P(x,1), "
           "and the law on its estimate are folded into two FIR filters on the outlet (jump-corrected) and U histories "
           "(preloaded with the "
           "known past, zero before it). Beside the loop, host_sim runs the same observer explicitly on the plant's "
           "grid "
           "(uh(., 0) = 0) as an independent reference: ||e|| = ||u - uh||, zero from t = 1 on up to the "
           "discretisation, "
           "so the loop reaches zero at 1 + t_F = 2 + D1 + D2 instead of t_F. Here: ||e(1.1)|| / ||e(0)|| = " +
           compact_number(e_ratio_i, 2) + " (case i), " + compact_number(e_ratio_ii, 2) +
           " (case ii); ||u|| at 1 + t_F + 0.05 = " + compact_number(after, 4) + " is " +
           compact_number(value_near(r.one, after, u) / r.one.peak_norm, 2) + " and " +
           compact_number(value_near(r.two, after, u) / r.two.peak_norm, 2) +
           " of the peak. With Gaussian noise of sigma = " + r.sigma +
           " on y (seed 1), the RMS of ||u|| over [1 + t_F, " +
           compact_number(r.noisy.trace.empty() ? 0.0 : r.noisy.trace.back().t_s, 4) + "] is " +
           compact_number(rms_gain, 3) + " sigma.";
}

}  // namespace

IndexSection write_outlet_section(const std::filesystem::path& out_dir,
                                  const std::map<std::string, pide::sim::RunResult>& results, double noise_sigma) {
    const OutletRuns r = outlet_runs(results, noise_sigma);
    const OutletCharts charts = outlet_charts(r, results);
    IndexSection section;
    section.id = "outlet";
    section.heading = "Outlet sensor only";
    section.text = outlet_text(r, noise_sigma);
    const std::vector<std::pair<IndexFigure, const LineChart*>> figures{
        {{"outlet_norms.svg",
          "||u(t)|| and the reference observer's error ||e(t)||, both cases, outlet sensor only; "
          "t = 1 and 1 + t_F dashed."},
         &charts.norms},
        {{"outlet_noise.svg", "Case (i) with noise of sigma = " + r.sigma +
                                  " on the outlet measurement: ||u|| and ||e|| "
                                  "settle at the noise level."},
         &charts.noise},
        {{"outlet_inputs.svg", "The input U(t) from the outlet sensor only, both cases and the noisy run, first " +
                                   compact_number(r.loop_end, 3) + " s."},
         &charts.inputs},
        {{"state_vs_outlet.svg",
          "State feedback (zero at t_F) against the outlet sensor only (zero at 1 + t_F), both "
          "cases."},
         &charts.versus},
    };
    for (const auto& [figure, c] : figures) {
        pide::gains::write_file_atomic(out_dir / figure.file, pide::plot::render_line_chart(*c));
        section.figures.push_back(figure);
    }
    return section;
}

}  // namespace pide::host_sim
