// pide/plot/chart_frame.hpp - the common frame of a 2-D chart.
//
// A PlotArea is the data rectangle in pixels. draw_axes() draws, in order:
// light grid lines at the major ticks (optional), the frame, tick marks with labels
// (log axes label decades as 10^k and add unlabelled minor ticks at 2..9 x
// 10^k when they fit), the axis labels and the title above the area.
// draw_colour_bar() draws a vertical bar of the scale with its own ticks.
#pragma once

#include <string>

#include "pide/plot/axis.hpp"
#include "pide/plot/colour_scale.hpp"
#include "pide/plot/svg_document.hpp"

namespace pide::plot {

struct PlotArea {
    double left = 70.0;
    double top = 40.0;
    double width = 600.0;
    double height = 360.0;
    double right() const { return left + width; }
    double bottom() const { return top + height; }
};

struct AxesLabels {
    std::string title;
    std::string x_label;
    std::string y_label;
};

/// Tick label text for a linear axis: the value with float noise removed.
std::string linear_tick_label(double value, double step);

void draw_axes(SvgDocument& doc, const PlotArea& area, const Axis& x, const Axis& y, const AxesLabels& labels,
               bool grid_lines = true);

void draw_colour_bar(SvgDocument& doc, const PlotArea& bar, const ColourScale& scale, const std::string& label);

}  // namespace pide::plot
