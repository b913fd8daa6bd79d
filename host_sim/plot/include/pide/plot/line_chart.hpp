// pide/plot/line_chart.hpp - x-y line charts (linear or log10 y axis).
//
// Each series is mapped to pixels, decimated to at most 4 points per pixel
// column (decimate.hpp) and drawn clipped to the plot area; on a log axis
// non-positive values sit on the lower edge. A series may carry a dash
// pattern (SVG stroke-dasharray) and point symbols every marker_spacing_px
// along x (staggered per series so symbols of different series do not
// coincide), so series differ by more than colour. The default colours are
// the Okabe-Ito set (distinguishable with the common colour-vision
// deficiencies). Vertical marker lines (for example t_F) are dashed and
// labelled at the top. A legend lists the labelled series with their dash
// and symbol. Ranges default to fit_range over all series.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pide/plot/axis.hpp"

namespace pide::plot {

enum class Symbol { none, circle, square, triangle, diamond };

struct Series {
    std::vector<double> x;
    std::vector<double> y;
    std::string label;
    std::string colour;  ///< empty: next colour of the default cycle
    double width_px = 1.6;
    std::string dash;  ///< SVG stroke-dasharray, empty for solid
    Symbol symbol = Symbol::none;
};

/// A distinct look for the k-th series of a comparison: k = 0 solid, then dashed,
/// dotted, dash-dot, ... each with its own symbol (k = 0 none).
void apply_series_style(Series& series, std::size_t k);

struct MarkerLine {
    double x = 0.0;
    std::string label;
    std::string colour = "#b03030";
};

struct LineChart {
    std::string title;
    std::string x_label;
    std::string y_label;
    Scale y_scale = Scale::linear;
    std::vector<Series> series;
    std::vector<MarkerLine> markers;
    std::optional<Range> x_range;
    std::optional<Range> y_range;
    double max_log_decades = 16.0;
    double marker_spacing_px = 90.0;
    double width_px = 820.0;
    double height_px = 440.0;
};

std::string render_line_chart(const LineChart& chart);

}  // namespace pide::plot
