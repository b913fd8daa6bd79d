// pide/cli/run_plots.hpp - the SVG pictures of one run.
//
//   field_map      u(x,t) as a colour map (t across, x up), t_F dashed; at most
//                  map_max_columns time columns (equal-colour runs merge, so
//                  smooth fields stay far below the worst case of ~1 MB)
//   field_surface  u(x,t) as a 3-D surface, as in the paper's figures, over
//                  t <= surface_window_s (the transport waves need about 0.05
//                  time units per cell to look smooth; later times are in the map)
//   norm           ||u(t)|| on a log10 axis with t_F = 1 + D1 + D2 marked
//   input          U(t) with t_F marked
// `caption` (for example "case (i), compensated") goes into every title.
#pragma once

#include <string>
#include <vector>

#include "pide/plot/grid_field.hpp"
#include "pide/plot/line_chart.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::cli {

inline constexpr double surface_window_s = 12.0;
inline constexpr std::size_t map_max_columns = 320;  ///< time columns of the colour map (about 2 px each)

struct RunPlots {
    std::string field_map_svg;
    std::string field_surface_svg;
    std::string norm_svg;
    std::string input_svg;
};

RunPlots make_run_plots(const pide::sim::RunResult& result, const std::string& caption);

/// The recorded field as a plot grid (horizontal = t, vertical = x).
pide::plot::GridField field_grid(const pide::sim::Field& field);

/// The rows of grid with t <= t_max_s (at least two).
pide::plot::GridField leading_times(const pide::plot::GridField& grid, double t_max_s);

/// ||u|| and U as chart series (label = caption).
pide::plot::Series norm_series(const pide::sim::RunResult& result, const std::string& label);
pide::plot::Series input_series(const pide::sim::RunResult& result, const std::string& label);

/// "t_F = 4" marker line.
pide::plot::MarkerLine finite_time_marker(double finite_time_s);

}  // namespace pide::cli
