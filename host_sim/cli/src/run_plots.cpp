#include "pide/cli/run_plots.hpp"

#include <algorithm>
#include <cmath>

#include "pide/plot/colour_map_chart.hpp"
#include "pide/plot/surface_chart.hpp"
#include "pide/plot/text_format.hpp"

namespace pide::cli {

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

std::string time_span_text(const GridField& grid) {
    if (grid.horizontal.empty()) return {};
    return ", " + compact_number(grid.horizontal.front(), 4) + " \u2264 t \u2264 " + compact_number(grid.horizontal.back(), 4) +
           " s";
}

RunPlots make_run_plots(const pide::sim::RunResult& result, const std::string& caption,
                        pide::sim::Scenario scenario) {
    RunPlots plots;
    const GridField grid = field_grid(result.field);
    const bool show_finite_time = scenario == pide::sim::Scenario::compensated;
    const MarkerLine t_f = loop_finite_time_marker(result);
    const std::string span = time_span_text(grid);

    ColourMapChart map;
    const FieldColouring colouring = field_colouring(grid);
    map.mapping = colouring.mapping;
    map.linear_below = colouring.linear_below;
    const bool log_colours = colouring.mapping == ValueMapping::signed_log;
    map.title = "u(x,t), " + caption + span + (log_colours ? "; signed log colour scale" : "");
    map.horizontal_label = time_label;
    map.vertical_label = position_label;
    map.value_label = std::string(state_label) + (log_colours ? ", signed log (linear below " +
                                                                    compact_number(colouring.linear_below, 2) + ")"
                                                              : "");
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
    norm.title = "||u(t)||, " + caption;
    norm.x_label = time_label;
    norm.y_label = norm_label;
    norm.y_scale = Scale::log10;
    norm.max_log_decades = 20.0;
    if (result.has_observer_error) {
        norm.title = "||u(t)|| and the observer error ||e(t)||, " + caption;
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
    input.title = "U(t), " + caption;
    input.x_label = time_label;
    input.y_label = input_label;
    input.series.push_back(input_series(result, {}));
    if (show_finite_time) input.markers.push_back(t_f);
    plots.input_svg = render_line_chart(input);
    return plots;
}

}  // namespace pide::cli
