#include "pide/cli/run_plots.hpp"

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

MarkerLine finite_time_marker(double finite_time_s) {
    return {finite_time_s, "t_F = " + compact_number(finite_time_s, 4), "#b03030"};
}

GridField leading_times(const GridField& grid, double t_max_s) {
    GridField out;
    out.vertical = grid.vertical;
    for (std::size_t h = 0; h < grid.horizontal.size(); ++h) {
        if (grid.horizontal[h] > t_max_s + 1e-9 && out.horizontal.size() >= 2) break;
        out.horizontal.push_back(grid.horizontal[h]);
        for (std::size_t v = 0; v < grid.vertical.size(); ++v) out.values.push_back(grid.at(h, v));
    }
    return out;
}

RunPlots make_run_plots(const pide::sim::RunResult& result, const std::string& caption) {
    RunPlots plots;
    const GridField grid = field_grid(result.field);
    const MarkerLine t_f = finite_time_marker(result.finite_time_s);

    ColourMapChart map;
    map.title = "u(x,t), " + caption;
    map.horizontal_label = "t";
    map.vertical_label = "x";
    map.value_label = "u";
    map.field = grid.thinned(map_max_columns, grid.vertical.size());
    map.markers.push_back(t_f);
    plots.field_map_svg = render_colour_map(map);

    SurfaceChart surface;
    surface.title = "u(x,t), " + caption;
    surface.horizontal_label = "t";
    surface.vertical_label = "x";
    surface.value_label = "u";
    surface.field = leading_times(grid, surface_window_s);
    surface.max_cells_horizontal = 241;
    surface.max_cells_vertical = 26;
    plots.field_surface_svg = render_surface(surface);

    LineChart norm;
    norm.title = "||u(t)||, " + caption;
    norm.x_label = "t";
    norm.y_label = "||u(t)|| (L2 over x)";
    norm.y_scale = Scale::log10;
    norm.max_log_decades = 20.0;
    norm.series.push_back(norm_series(result, {}));
    norm.markers.push_back(t_f);
    plots.norm_svg = render_line_chart(norm);

    LineChart input;
    input.title = "U(t), " + caption;
    input.x_label = "t";
    input.y_label = "U(t)";
    input.series.push_back(input_series(result, {}));
    input.markers.push_back(t_f);
    plots.input_svg = render_line_chart(input);
    return plots;
}

}  // namespace pide::cli
