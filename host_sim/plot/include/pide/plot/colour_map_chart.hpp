// pide/plot/colour_map_chart.hpp - a field as coloured cells with a colour bar.
//
// Cell (h, v) covers [edge_h, edge_h+1] x [edge_v, edge_v+1] (cell_edges of
// the nodes) and is filled with the scale's colour of its value, quantised
// to `levels` bands; vertically adjacent cells of the same band are merged
// into one rectangle, which keeps smooth fields small on disk. The value
// range defaults to [-m, m], m = max |value| (symmetric, for signed values;
// one-signed values get [0, max] or [min, 0] and the sequential palette) or
// [min, max].
// Cells whose value is >= `mark_at_or_above` get a cross, cells flagged in
// `inconclusive` a dotted ring; with `annotate_values` each cell also prints
// its value, centred ("?" after an inconclusive one), when it is large enough.
// mapping = signed_log colours by sign(v) log10(1 + |v|/c) (colour_scale.hpp),
// c = linear_below, for fields that grow by decades; the colour bar then
// has ticks at 0 and +-10^k.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pide/plot/colour_scale.hpp"
#include "pide/plot/grid_field.hpp"
#include "pide/plot/line_chart.hpp"

namespace pide::plot {

struct ColourMapChart {
    std::string title;
    std::string horizontal_label;
    std::string vertical_label;
    std::string value_label;
    GridField field;
    Palette palette = Palette::diverging;
    bool symmetric_range = true;
    std::optional<Range> value_range;
    int levels = 49;  // odd: zero of a symmetric range sits mid-band (white)
    ValueMapping mapping = ValueMapping::linear;
    double linear_below = 1.0;  ///< c of signed_log
    std::vector<MarkerLine> markers;
    std::optional<double> mark_at_or_above;
    std::vector<bool> inconclusive;  ///< per cell (as field.values), empty: none
    bool annotate_values = false;
    double width_px = 820.0;
    double height_px = 440.0;
};

/// The value range the chart uses (explicit, or derived from the field).
Range colour_map_value_range(const ColourMapChart& chart);

/// The palette the chart uses: diverging only for a range with both signs.
Palette colour_map_palette(const ColourMapChart& chart);

std::string render_colour_map(const ColourMapChart& chart);

}  // namespace pide::plot
