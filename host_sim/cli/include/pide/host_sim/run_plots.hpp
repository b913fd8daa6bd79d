// pide/host_sim/run_plots.hpp - the SVG pictures of one run.
//
// Every picture shows the time window [0, plot_window_end_s]: up to where
// ||u(t)|| stays below kQuietFraction of its peak (the whole run when it never
// does, as in the open loop), which is where things happen; the CSV files hold
// the whole run, and the titles say which part is shown.
//
//   field_map      u(x,t) as a colour map (t across, x up) over the window; at
//                  most map_max_columns time columns (equal-colour runs merge, so
//                  smooth fields stay far below the worst case of ~1 MB). A field
//                  that grows by more than grows_by_decades is coloured on a signed
//                  log scale (said in the title and on the colour bar), so its
//                  early values are not washed out by the late ones
//   field_surface  u(x,t) as a 3-D surface over the window, as in the paper's
//                  figures, at most surface_max_columns time cells (0.1 s per cell
//                  at 30 s: the transport waves, period 1 s, stay smooth)
//   norm           ||u(t)|| on a log10 axis; for outlet feedback also the reference
//                  observer's error ||e(t)|| and t = 1 (from where e is zero)
//   input          U(t) (for the open loop, U = 0: its axis says so)
// t_F = 1 + D1 + D2 is marked (dashed) on the map, norm and input of the
// compensated scenario only: it is the compensated loop's finite time.
// `caption` (for example "case (i), compensated") goes into every title, with
// the time span of the run. Axes carry units: t [s], dimensionless x, u, U [-].
#pragma once

#include <string>
#include <vector>

#include "pide/plot/colour_scale.hpp"
#include "pide/plot/grid_field.hpp"
#include "pide/plot/line_chart.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

inline constexpr std::size_t map_max_columns = 320;      ///< time columns of the colour map (about 2 px each)
inline constexpr std::size_t surface_max_columns = 300;  ///< time cells of the surface
inline constexpr double grows_by_decades = 1.0;          ///< max |u| above 10^this x max |u(., 0)|: signed log map
inline constexpr double kQuietFraction = 1e-3;           ///< ||u|| below this share of its peak: nothing happens

/// Axis labels with units.
inline constexpr const char* time_label = "t [s]";
inline constexpr const char* position_label = "x [-]";
inline constexpr const char* state_label = "u [-]";
inline constexpr const char* norm_label = "||u(t)|| [-] (L2 over x)";
inline constexpr const char* input_label = "U(t) [-]";

struct RunPlots {
    std::string field_map_svg;
    std::string field_surface_svg;
    std::string norm_svg;
    std::string input_svg;
};

/// The first trace time from which ||u(t)|| stays below kQuietFraction of its peak; the
/// last trace time when it never settles (or the trace is empty: 0).
double quiet_from_s(const pide::sim::RunResult& result);

/// The end of the pictures' time window: quiet_from_s plus a fifth of it (at least 1 s),
/// rounded up to a whole second, at least at_least_s, at most the run's last trace time.
double plot_window_end_s(const pide::sim::RunResult& result, double at_least_s = 0.0);

/// ", 0 <= t <= W s of T s" for titles (empty when the window is the whole run: ", 0 <= t <= T s").
std::string window_text(const pide::sim::RunResult& result, double window_end_s);

RunPlots make_run_plots(const pide::sim::RunResult& result, const std::string& caption, pide::sim::Scenario scenario);

/// The recorded field as a plot grid (horizontal = t, vertical = x).
pide::plot::GridField field_grid(const pide::sim::Field& field);

/// Linear, or for a field whose max |u| exceeds 10^grows_by_decades times that of its first
/// time, signed log with the linear part below a twentieth of that first max |u|.
struct FieldColouring {
    pide::plot::ValueMapping mapping = pide::plot::ValueMapping::linear;
    double linear_below = 1.0;
};
FieldColouring field_colouring(const pide::plot::GridField& grid);

/// ||u|| and U as chart series (label = caption).
pide::plot::Series norm_series(const pide::sim::RunResult& result, const std::string& label);
pide::plot::Series input_series(const pide::sim::RunResult& result, const std::string& label);
/// ||e|| = ||u - uh|| of the reference observer (outlet feedback; empty without one).
pide::plot::Series observer_error_series(const pide::sim::RunResult& result, const std::string& label);

/// "t_F = 4" marker line.
pide::plot::MarkerLine finite_time_marker(double finite_time_s);
/// The run's own finite time: t_F, or "1 + t_F" for outlet feedback (RunResult::loop_finite_time_s).
pide::plot::MarkerLine loop_finite_time_marker(const pide::sim::RunResult& result);

/// ", 0 <= t <= 30 s" (with the sign U+2264): the time span of a grid, for titles.
std::string time_span_text(const pide::plot::GridField& grid);

}  // namespace pide::host_sim
