// pide/plot/surface_chart.hpp - a field drawn as a shaded 3-D surface.
//
// The field is thinned to at most max_cells_* nodes per direction and put in
// a box [0, box_h] x [0, box_v] x [0, box_z] (horizontal, vertical, value).
// With azimuth a and elevation e, a box point (X, Y, Z) centred on the box
// projects to
//   screen_right = X cos a + Y sin a
//   screen_up    = Z cos e + (-X sin a + Y cos a) sin e
//   depth        = (-X sin a + Y cos a) cos e - Z sin e
// and is scaled to fit the plot area. Cells are quadrilaterals filled by the
// colour of their mean value and drawn farthest first (painter's order) over
// the two back walls and the floor, which carry the tick grid. A node whose
// value is not finite is outside the domain: cells lose that corner (a cell
// with three finite corners is drawn as a triangle, so a kernel on the
// triangle x <= y gets a straight diagonal edge), cells with fewer are not drawn.
// The diverging palette is symmetric about 0 for values of both signs; one-signed
// values are coloured with the sequential palette over their own range.
#pragma once

#include <optional>
#include <string>

#include "pide/plot/colour_scale.hpp"
#include "pide/plot/grid_field.hpp"

namespace pide::plot {

struct SurfaceChart {
    std::string title;
    std::string horizontal_label;
    std::string vertical_label;
    std::string value_label;
    GridField field;
    std::size_t max_cells_horizontal = 90;
    std::size_t max_cells_vertical = 34;
    double azimuth_deg = 28.0;
    double elevation_deg = 26.0;
    double box_h = 1.7;
    double box_v = 1.0;
    double box_z = 0.9;
    Palette palette = Palette::diverging;
    std::optional<Range> value_range;  ///< default: nice range of the values
    double width_px = 820.0;
    double height_px = 520.0;
};

/// Projection of a box point (already centred) to (right, up, depth).
struct Projected {
    double right = 0.0;
    double up = 0.0;
    double depth = 0.0;
};
Projected project(double x, double y, double z, double azimuth_deg, double elevation_deg);

std::string render_surface(const SurfaceChart& chart);

}  // namespace pide::plot
