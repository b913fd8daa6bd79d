// pide/plot/chart_frame.hpp - the common frame of a 2-D chart.
//
// A PlotArea is the data rectangle in pixels. draw_axes() draws, in order:
// light grid lines at the major ticks (optional), the frame, tick marks with labels
// (log axes label decades as 10^k and add unlabelled minor ticks at 2..9 x
// 10^k when they fit), the axis labels and the title above the area.
// draw_colour_bar() draws a vertical bar of the scale with its own ticks.
#pragma once

#include <string>
#include <vector>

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

inline constexpr double title_size_px = 15.0;
inline constexpr double title_line_px = 19.0;

/// Rough width of text in Helvetica at size_px (0.6 em per character: an upper bound for
/// most labels, used to keep text apart, not to typeset).
double text_width_px(const std::string& text, double size_px);

/// The title in lines, broken at spaces (after a ';' when that keeps at least half the
/// width), each at most max_width_px wide at title_size_px (a single longer word overflows).
std::vector<std::string> title_lines(const std::string& title, double max_width_px);

/// Draws the title lines centred on centre_x, the last line's baseline at last_baseline_y.
/// Returns the number of lines. max_width_px: as title_lines.
std::size_t draw_title(SvgDocument& doc, const std::string& title, double centre_x, double last_baseline_y,
                       double max_width_px);

/// The widest title line that fits centred on centre_x in the document, 10 px from its edges.
double title_width_for(const SvgDocument& doc, double centre_x);

void draw_axes(SvgDocument& doc, const PlotArea& area, const Axis& x, const Axis& y, const AxesLabels& labels,
               bool grid_lines = true);

void draw_colour_bar(SvgDocument& doc, const PlotArea& bar, const ColourScale& scale, const std::string& label);

}  // namespace pide::plot
