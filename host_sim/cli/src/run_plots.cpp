#include "pide/host_sim/run_plots.hpp"

#include <algorithm>
#include <cmath>

#include "pide/plot/colour_map_chart.hpp"
#include "pide/plot/surface_chart.hpp"
#include "pide/plot/text_format.hpp"

namespace pide::host_sim {

using namespace pide::plot;

GridField field_grid(const pide::sim::Field& field) {
    GridField grid{field.t_s, field.x, field.u};
    grid.validate();
    return grid;
}

FieldColouring field_colouring(const GridField& grid) {
    double first = 0.0;
    double largest = 0.0;
    for (std::size_t h = 0; h < grid.horizontal.size(); ++h) {
        double row = 0.0;
        for (std::size_t v = 0; v < grid.vertical.size(); ++v) {
            const double a = std::fabs(grid.at(h, v));
            if (std::isfinite(a)) row = std::max(row, a);
        }
        if (first == 0.0) first = row;
        largest = std::max(largest, row);
    }
    if (!(first > 0.0) || !(largest > std::pow(10.0, grows_by_decades) * first)) return {};
    return {ValueMapping::signed_log, first / 20.0};
}

Series norm_series(const pide::sim::RunResult& result, const std::string& label) {
    Series s;
    s.label = label;
    s.x.reserve(result.trace.size());
    s.y.reserve(result.trace.size());
    for (const auto& row : result.trace) {
        s.x.push_back(row.t_s);
        s.y.push_back(row.u_norm);
    }
    return s;
}

Series input_series(const pide::sim::RunResult& result, const std::string& label) {
    Series s;
    s.label = label;
    for (const auto& row : result.trace) {
        s.x.push_back(row.t_s);
        s.y.push_back(row.input);
    }
    return s;
}

Series observer_error_series(const pide::sim::RunResult& result, const std::string& label) {
    Series s;
    s.label = label;
    if (!result.has_observer_error) return s;
    for (const auto& row : result.trace) {
        s.x.push_back(row.t_s);
        s.y.push_back(row.e_norm);
    }
    return s;
}

MarkerLine finite_time_marker(double finite_time_s) {
    return {finite_time_s, "t_F = " + compact_number(finite_time_s, 4), "#b03030"};
}

MarkerLine loop_finite_time_marker(const pide::sim::RunResult& result) {
    if (!result.has_observer_error) return finite_time_marker(result.finite_time_s);
    const double t_s = result.loop_finite_time_s();
    return {t_s, "1 + t_F = " + compact_number(t_s, 4), "#b03030"};
}

double quiet_from_s(const pide::sim::RunResult& result) {
    const auto& trace = result.trace;
    if (trace.empty()) return 0.0;
    double peak = 0.0;
    for (const auto& row : trace)
        if (std::isfinite(row.u_norm)) peak = std::max(peak, row.u_norm);
    std::size_t first_quiet = trace.size();
    for (std::size_t i = trace.size(); i-- > 0;) {
        if (!(trace[i].u_norm < kQuietFraction * peak)) break;
        first_quiet = i;
    }
    return first_quiet < trace.size() ? trace[first_quiet].t_s : trace.back().t_s;
}

double plot_window_end_s(const pide::sim::RunResult& result, double at_least_s) {
    if (result.trace.empty()) return at_least_s;
    const double run_end = result.trace.back().t_s;
    const double quiet = quiet_from_s(result);
    const double end = std::ceil(std::max(quiet + std::max(1.0, 0.2 * quiet), at_least_s));
    return std::min(end, run_end);
}

std::string window_text(const pide::sim::RunResult& result, double window_end_s) {
    const double run_end = result.trace.empty() ? window_end_s : result.trace.back().t_s;
    std::string text = ", 0 \u2264 t \u2264 " + compact_number(window_end_s, 4) + " s";
    if (window_end_s < run_end) text += " of " + compact_number(run_end, 4) + " s";
    return text;
}

namespace {

/// The rows of grid with t <= end_s.
GridField cropped(const GridField& grid, double end_s) {
    GridField out;
    out.vertical = grid.vertical;
    const std::size_t nv = grid.vertical.size();
    for (std::size_t h = 0; h < grid.horizontal.size(); ++h) {
        if (grid.horizontal[h] > end_s + 1e-9 && out.horizontal.size() >= 2) break;
        out.horizontal.push_back(grid.horizontal[h]);
        out.values.insert(out.values.end(), grid.values.begin() + static_cast<std::ptrdiff_t>(h * nv),
                          grid.values.begin() + static_cast<std::ptrdiff_t>((h + 1) * nv));
    }
    return out;
}

}  // namespace

RunPlots make_run_plots(const pide::sim::RunResult& result, const std::string& caption, pide::sim::Scenario scenario) {
    RunPlots plots;
    const bool show_finite_time = scenario == pide::sim::Scenario::compensated;
    const MarkerLine t_f = loop_finite_time_marker(result);
    const double window_end = plot_window_end_s(result, show_finite_time ? t_f.x + 1.0 : 0.0);
    const GridField grid = cropped(field_grid(result.field), window_end);
    const bool cut = !result.trace.empty() && window_end < result.trace.back().t_s;
    const std::string span = window_text(result, window_end) + (cut ? " (field.csv: the whole run)" : "");
    const pide::plot::Range window{0.0, window_end};

    ColourMapChart map;
    const FieldColouring colouring = field_colouring(grid);
    map.mapping = colouring.mapping;
    map.linear_below = colouring.linear_below;
    const bool log_colours = colouring.mapping == ValueMapping::signed_log;
    map.title = "u(x,t), " + caption + span + (log_colours ? "; signed log colour scale" : "");
    map.horizontal_label = time_label;
    map.vertical_label = position_label;
    map.value_label =
        std::string(state_label) +
        (log_colours ? ", signed log (linear below " + compact_number(colouring.linear_below, 2) + ")" : "");
    map.field = grid.thinned(map_max_columns, grid.vertical.size());
    if (show_finite_time) map.markers.push_back(t_f);
    plots.field_map_svg = render_colour_map(map);

    SurfaceChart surface;
    surface.title = "u(x,t), " + caption + span;
    surface.horizontal_label = time_label;
    surface.vertical_label = position_label;
    surface.value_label = state_label;
    surface.field = grid;
    surface.max_cells_horizontal = surface_max_columns + 1;
    surface.max_cells_vertical = 26;
    plots.field_surface_svg = render_surface(surface);

    LineChart norm;
    norm.title = "||u(t)||, " + caption + window_text(result, window_end);
    norm.x_range = window;
    norm.x_label = time_label;
    norm.y_label = norm_label;
    norm.y_scale = Scale::log10;
    norm.max_log_decades = 20.0;
    if (result.has_observer_error) {
        norm.title = "||u(t)|| and the observer error ||e(t)||, " + caption + window_text(result, window_end);
        norm.y_label = "||u(t)||, ||e(t)|| [-] (L2 over x)";
        norm.series.push_back(norm_series(result, "||u||"));
        Series error = observer_error_series(result, "||e|| = ||u - uh|| (reference observer)");
        apply_series_style(error, 1);
        norm.series.push_back(std::move(error));
        norm.markers.push_back({1.0, "t = 1", "#606060"});
    } else {
        norm.series.push_back(norm_series(result, {}));
    }
    if (show_finite_time) norm.markers.push_back(t_f);
    plots.norm_svg = render_line_chart(norm);

    LineChart input;
    input.title = "U(t), " + caption + window_text(result, window_end);
    input.x_range = window;
    input.x_label = time_label;
    input.y_label = input_label;
    if (scenario == pide::sim::Scenario::open) {
        input.title = "U(t) = 0 for all t: open loop (no input applied), " + caption;
        input.y_label = "U(t) [-] (0: open loop)";
        input.y_range = pide::plot::Range{-1.0, 1.0};
    }
    input.series.push_back(input_series(result, {}));
    if (show_finite_time) input.markers.push_back(t_f);
    plots.input_svg = render_line_chart(input);
    return plots;
}

}  // namespace pide::host_sim
