#include "pide/plot/line_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "pide/plot/chart_frame.hpp"
#include "pide/plot/decimate.hpp"

namespace pide::plot {

namespace {

// Okabe and Ito, "Color Universal Design" (2008): blue, vermillion, bluish green,
// reddish purple, orange, sky blue, black.
constexpr const char* default_colours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                           "#e69f00", "#56b4e9", "#000000"};
constexpr const char* comparison_dashes[] = {"", "9 4", "2 3", "11 3 2 3", "5 5"};
constexpr Symbol comparison_symbols[] = {Symbol::none, Symbol::circle, Symbol::triangle, Symbol::square,
                                         Symbol::diamond};
constexpr double symbol_radius_px = 4.0;

Range default_x_range(const LineChart& chart) {
    std::vector<double> xs;
    for (const Series& s : chart.series) xs.insert(xs.end(), s.x.begin(), s.x.end());
    for (const MarkerLine& m : chart.markers) xs.push_back(m.x);
    if (xs.empty()) return {0.0, 1.0};
    const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
    if (*hi > *lo) return {*lo, *hi};
    return nice_linear_range(*lo, *hi);
}

Range default_y_range(const LineChart& chart) {
    std::vector<double> ys;
    for (const Series& s : chart.series) ys.insert(ys.end(), s.y.begin(), s.y.end());
    return fit_range(ys, chart.y_scale, chart.max_log_decades);
}

void draw_symbol(SvgDocument& doc, Symbol symbol, Point at, const std::string& colour) {
    const Stroke outline{colour, 1.4, {}};
    const double r = symbol_radius_px;
    switch (symbol) {
        case Symbol::none: return;
        case Symbol::circle: doc.circle(at, r, "#fff", &outline); return;
        case Symbol::square: doc.rect(at.x - 0.85 * r, at.y - 0.85 * r, 1.7 * r, 1.7 * r, "#fff", &outline); return;
        case Symbol::triangle: {
            const std::array<Point, 3> corners{{{at.x, at.y - 1.1 * r}, {at.x + r, at.y + 0.7 * r}, {at.x - r, at.y + 0.7 * r}}};
            doc.polygon(corners, "#fff", &outline);
            return;
        }
        case Symbol::diamond: {
            const std::array<Point, 4> corners{{{at.x, at.y - 1.15 * r}, {at.x + r, at.y}, {at.x, at.y + 1.15 * r}, {at.x - r, at.y}}};
            doc.polygon(corners, "#fff", &outline);
            return;
        }
    }
}

/// Symbols on the drawn line every `spacing` px, starting at area.left + offset; points
/// must be ordered in x (a time series). Positions outside the area are skipped.
void draw_symbols(SvgDocument& doc, const std::vector<Point>& points, Symbol symbol, const std::string& colour,
                  const PlotArea& area, double spacing, double offset) {
    if (symbol == Symbol::none || points.size() < 2 || !(spacing > 0.0)) return;
    std::size_t i = 1;
    for (double px = area.left + offset; px <= area.right(); px += spacing) {
        while (i < points.size() && points[i].x < px) ++i;
        if (i >= points.size()) return;
        const Point& a = points[i - 1];
        const Point& b = points[i];
        if (!(a.x <= px)) continue;
        const double w = b.x > a.x ? (px - a.x) / (b.x - a.x) : 0.0;
        const Point at{px, a.y + w * (b.y - a.y)};
        if (at.y < area.top || at.y > area.bottom()) continue;
        draw_symbol(doc, symbol, at, colour);
    }
}

}  // namespace

void apply_series_style(Series& series, std::size_t k) {
    series.colour = default_colours[k % std::size(default_colours)];
    series.dash = comparison_dashes[k % std::size(comparison_dashes)];
    series.symbol = comparison_symbols[k % std::size(comparison_symbols)];
}

std::string render_line_chart(const LineChart& chart) {
    for (const Series& s : chart.series) {
        if (s.x.size() != s.y.size()) throw std::invalid_argument("series '" + s.label + "': x and y sizes differ");
    }
    SvgDocument doc(chart.width_px, chart.height_px);
    const bool has_legend =
        std::any_of(chart.series.begin(), chart.series.end(), [](const Series& s) { return !s.label.empty(); });
    PlotArea area;
    area.left = 78.0;
    std::size_t longest_label = 0;
    for (const Series& s : chart.series) longest_label = std::max(longest_label, s.label.size());
    // Legend: 30 px sample line, 6 px gap, about 0.6 em per character at 12 px.
    const double legend_px = has_legend ? 16.0 + 36.0 + 7.2 * static_cast<double>(longest_label) + 12.0 : 28.0;
    area.width = chart.width_px - area.left - legend_px;
    const double centre = area.left + 0.5 * area.width;
    const std::size_t extra_lines =
        std::max<std::size_t>(1, title_lines(chart.title, title_width_for(doc, centre)).size()) - 1;
    area.top = 46.0 + title_line_px * static_cast<double>(extra_lines);
    area.height = chart.height_px - area.top - 62.0;

    const Axis x{chart.x_range.value_or(default_x_range(chart)), Scale::linear, area.left, area.right()};
    const Axis y{chart.y_range.value_or(default_y_range(chart)), chart.y_scale, area.bottom(), area.top};
    draw_axes(doc, area, x, y, {chart.title, chart.x_label, chart.y_label});

    const std::string clip = doc.define_clip_rect(area.left, area.top, area.width, area.height);
    doc.open_group(clip);
    std::size_t colour_index = 0;
    std::vector<std::string> colours;
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
        const Series& s = chart.series[k];
        std::string colour = s.colour;
        if (colour.empty()) colour = default_colours[colour_index++ % std::size(default_colours)];
        colours.push_back(colour);
        std::vector<Point> pixels;
        pixels.reserve(s.x.size());
        for (std::size_t i = 0; i < s.x.size(); ++i) pixels.push_back({x.to_pixel(s.x[i]), y.to_pixel(s.y[i])});
        const std::vector<Point> thin = decimate_by_column(pixels, 1.0);
        doc.polyline(thin, {colour, s.width_px, s.dash});
        double offset = std::fmod(0.5 * chart.marker_spacing_px + 23.0 * static_cast<double>(k),
                                  chart.marker_spacing_px);
        if (offset < 10.0) offset += chart.marker_spacing_px;  // not on the frame
        draw_symbols(doc, thin, s.symbol, colour, area, chart.marker_spacing_px, offset);
    }
    for (const MarkerLine& m : chart.markers) {
        const double px = x.to_pixel(m.x);
        doc.line({px, area.top}, {px, area.bottom()}, {m.colour, 1.2, "6 4"});
    }
    doc.close_group();
    // Labels left to right; one that would run into the previous label of its row drops a row.
    std::vector<const MarkerLine*> labelled;
    for (const MarkerLine& m : chart.markers)
        if (!m.label.empty()) labelled.push_back(&m);
    std::sort(labelled.begin(), labelled.end(), [](const MarkerLine* a, const MarkerLine* b) { return a->x < b->x; });
    std::vector<double> row_end;  // right edge of the last label in each row [px]
    for (const MarkerLine* m : labelled) {
        TextStyle style;
        style.size_px = 11.0;
        style.colour = m->colour;
        const double left = x.to_pixel(m->x) + 4.0;
        std::size_t row = 0;
        while (row < row_end.size() && left < row_end[row] + 4.0) ++row;
        if (row == row_end.size()) row_end.push_back(0.0);
        row_end[row] = left + text_width_px(m->label, style.size_px);
        doc.text({left, area.top + 14.0 + 14.0 * static_cast<double>(row)}, m->label, style);
    }

    if (has_legend) {
        double row_y = area.top + 14.0;
        const double legend_x = area.right() + 16.0;
        for (std::size_t i = 0; i < chart.series.size(); ++i) {
            if (chart.series[i].label.empty()) continue;
            doc.line({legend_x, row_y - 4.0}, {legend_x + 30.0, row_y - 4.0},
                     {colours[i], 2.2, chart.series[i].dash});
            draw_symbol(doc, chart.series[i].symbol, {legend_x + 15.0, row_y - 4.0}, colours[i]);
            TextStyle style;
            style.size_px = 12.0;
            doc.text({legend_x + 36.0, row_y}, chart.series[i].label, style);
            row_y += 20.0;
        }
    }
    return doc.finish();
}

}  // namespace pide::plot
