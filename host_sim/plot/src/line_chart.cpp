#include "pide/plot/line_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "pide/plot/chart_frame.hpp"
#include "pide/plot/decimate.hpp"
#include "pide/plot/text_format.hpp"

namespace pide::plot {

namespace {

// Okabe and Ito, "Color Universal Design" (2008): blue, vermillion, bluish green,
// reddish purple, orange, sky blue, black.
constexpr const char* default_colours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000"};
constexpr const char* comparison_dashes[] = {"", "9 4", "2 3", "11 3 2 3", "5 5"};
constexpr Symbol comparison_symbols[] = {Symbol::none, Symbol::circle, Symbol::triangle, Symbol::square,
                                         Symbol::diamond};
constexpr double symbol_radius_px = 4.0;
constexpr double kLegendRightMaxShare = 0.22;  ///< a wider legend goes below the area
constexpr double kLegendRowPx = 18.0;
constexpr const char* kFloorColour = "#707070";

/// A value a log axis cannot show above its lower end (non-positive, or below it).
bool below_log_floor(const Axis& y, double value) {
    return y.scale == Scale::log10 && !std::isnan(value) && !(value >= y.data.lo);
}

/// Where a legend entry goes below the area: its row and its left edge from area.left.
struct LegendSlot {
    std::size_t series = 0;
    std::size_t row = 0;
    double x_px = 0.0;
};

/// The labelled series in rows as wide as the area (each entry: sample line, text, gap).
std::vector<LegendSlot> legend_rows(const LineChart& chart, const PlotArea& area) {
    std::vector<LegendSlot> slots;
    std::size_t row = 0;
    double x_px = 0.0;
    for (std::size_t i = 0; i < chart.series.size(); ++i) {
        if (chart.series[i].label.empty()) continue;
        const double entry_px = 36.0 + text_width_px(chart.series[i].label, 12.0) + 18.0;
        if (x_px > 0.0 && x_px + entry_px > area.width) {
            ++row;
            x_px = 0.0;
        }
        slots.push_back({i, row, x_px});
        x_px += entry_px;
    }
    return slots;
}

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
        const std::array<Point, 3> corners{
            {{at.x, at.y - 1.1 * r}, {at.x + r, at.y + 0.7 * r}, {at.x - r, at.y + 0.7 * r}}};
        doc.polygon(corners, "#fff", &outline);
        return;
    }
    case Symbol::diamond: {
        const std::array<Point, 4> corners{
            {{at.x, at.y - 1.15 * r}, {at.x + r, at.y}, {at.x, at.y + 1.15 * r}, {at.x - r, at.y}}};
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

void draw_legend_entry(SvgDocument& doc, const Series& series, const std::string& colour, Point baseline_left) {
    const double y = baseline_left.y - 4.0;
    doc.line({baseline_left.x, y}, {baseline_left.x + 30.0, y}, {colour, 2.2, series.dash});
    draw_symbol(doc, series.symbol, {baseline_left.x + 15.0, y}, colour);
    TextStyle style;
    style.size_px = 12.0;
    doc.text({baseline_left.x + 36.0, baseline_left.y}, series.label, style);
}

}  // namespace

void apply_series_style(Series& series, std::size_t k) {
    series.colour = default_colours[k % std::size(default_colours)];
    series.dash = comparison_dashes[k % std::size(comparison_dashes)];
    series.symbol = comparison_symbols[k % std::size(comparison_symbols)];
}

namespace {

/// Where the plot area and the legend go.
struct LineChartLayout {
    PlotArea area;
    bool has_legend = false;
    bool legend_below = false;
    std::vector<LegendSlot> legend;  ///< legend_below: the entries' rows
};

LineChartLayout line_chart_layout(const LineChart& chart, const SvgDocument& doc) {
    LineChartLayout layout;
    PlotArea& area = layout.area;
    layout.has_legend =
        std::any_of(chart.series.begin(), chart.series.end(), [](const Series& s) { return !s.label.empty(); });
    area.left = 78.0;
    std::size_t longest_label = 0;
    for (const Series& s : chart.series) longest_label = std::max(longest_label, s.label.size());
    // Legend beside the area when narrow (30 px sample line, 6 px gap, text), else in rows below it.
    const double legend_right_px = 16.0 + 36.0 + 7.2 * static_cast<double>(longest_label) + 12.0;
    layout.legend_below = layout.has_legend && legend_right_px > kLegendRightMaxShare * chart.width_px;
    area.width = chart.width_px - area.left - (layout.has_legend && !layout.legend_below ? legend_right_px : 28.0);
    if (layout.legend_below) layout.legend = legend_rows(chart, area);
    const std::size_t legend_row_count = layout.legend.empty() ? 0 : layout.legend.back().row + 1;
    const double centre = area.left + 0.5 * area.width;
    const std::size_t extra_lines =
        std::max<std::size_t>(1, title_lines(chart.title, title_width_for(doc, centre)).size()) - 1;
    area.top = 46.0 + title_line_px * static_cast<double>(extra_lines);
    area.height = chart.height_px - area.top - 62.0 - kLegendRowPx * static_cast<double>(legend_row_count);
    return layout;
}

/// What drawing the series decided: each series' colour, and whether a value fell below the log floor.
struct DrawnSeries {
    std::vector<std::string> colours;
    bool below_floor = false;
};

/// The series (clipped to the area, decimated per pixel column, with their symbols) and the marker lines.
DrawnSeries draw_series(SvgDocument& doc, const LineChart& chart, const PlotArea& area, const Axis& x, const Axis& y) {
    DrawnSeries drawn;
    const std::string clip = doc.define_clip_rect(area.left, area.top, area.width, area.height);
    doc.open_group(clip);
    std::size_t colour_index = 0;
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
        const Series& s = chart.series[k];
        std::string colour = s.colour;
        if (colour.empty()) colour = default_colours[colour_index++ % std::size(default_colours)];
        drawn.colours.push_back(colour);
        std::vector<Point> pixels;
        pixels.reserve(s.x.size());
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            // Points beyond the x range are clipped: keep only the one next to each end of it.
            const bool before = i + 1 < s.x.size() && s.x[i + 1] < x.data.lo;
            const bool after = i > 0 && s.x[i - 1] > x.data.hi;
            if (before || after) continue;
            double py = y.to_pixel(s.y[i]);
            if (below_log_floor(y, s.y[i])) {  // drawn on the floor, which is marked below
                py = area.bottom();
                drawn.below_floor = true;
            }
            pixels.push_back({x.to_pixel(s.x[i]), py});
        }
        const std::vector<Point> thin = decimate_by_column(pixels, 1.0);
        doc.polyline(thin, {colour, s.width_px, s.dash});
        double offset =
            std::fmod(0.5 * chart.marker_spacing_px + 23.0 * static_cast<double>(k), chart.marker_spacing_px);
        if (offset < 10.0) offset += chart.marker_spacing_px;  // not on the frame
        draw_symbols(doc, thin, s.symbol, colour, area, chart.marker_spacing_px, offset);
    }
    for (const MarkerLine& m : chart.markers) {
        const double px = x.to_pixel(m.x);
        doc.line({px, area.top}, {px, area.bottom()}, {m.colour, 1.2, "6 4"});
    }
    doc.close_group();
    return drawn;
}

void draw_floor_note(SvgDocument& doc, const PlotArea& area, const Axis& y) {
    doc.line({area.left, area.bottom() - 1.0}, {area.right(), area.bottom() - 1.0}, {kFloorColour, 1.4, "1 3"});
    TextStyle style;
    style.size_px = 10.5;
    style.anchor = Anchor::end;
    style.colour = kFloorColour;
    doc.text({area.right() - 4.0, area.bottom() - 5.0},
             "floor " + compact_number(y.data.lo, 2) + ": smaller values are drawn on this line", style);
}

/// Marker labels left to right; one that would run into the previous label of its row drops a row.
void draw_marker_labels(SvgDocument& doc, const LineChart& chart, const PlotArea& area, const Axis& x) {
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
}

void draw_legend(SvgDocument& doc, const LineChart& chart, const LineChartLayout& layout,
                 const std::vector<std::string>& colours) {
    const PlotArea& area = layout.area;
    if (layout.legend_below) {
        for (const LegendSlot& slot : layout.legend)
            draw_legend_entry(
                doc, chart.series[slot.series], colours[slot.series],
                {area.left + slot.x_px, area.bottom() + 62.0 + kLegendRowPx * static_cast<double>(slot.row)});
    } else if (layout.has_legend) {
        double row_y = area.top + 14.0;
        for (std::size_t i = 0; i < chart.series.size(); ++i) {
            if (chart.series[i].label.empty()) continue;
            draw_legend_entry(doc, chart.series[i], colours[i], {area.right() + 16.0, row_y});
            row_y += 20.0;
        }
    }
}

}  // namespace

std::string render_line_chart(const LineChart& chart) {
    for (const Series& s : chart.series) {
        if (s.x.size() != s.y.size()) throw std::invalid_argument("series '" + s.label + "': x and y sizes differ");
    }
    SvgDocument doc(chart.width_px, chart.height_px);
    const LineChartLayout layout = line_chart_layout(chart, doc);
    const PlotArea& area = layout.area;
    const Axis x{chart.x_range.value_or(default_x_range(chart)), Scale::linear, area.left, area.right()};
    const Axis y{chart.y_range.value_or(default_y_range(chart)), chart.y_scale, area.bottom(), area.top};
    draw_axes(doc, area, x, y, {chart.title, chart.x_label, chart.y_label});
    const DrawnSeries drawn = draw_series(doc, chart, area, x, y);
    if (drawn.below_floor) draw_floor_note(doc, area, y);
    draw_marker_labels(doc, chart, area, x);
    draw_legend(doc, chart, layout, drawn.colours);
    return doc.finish();
}

}  // namespace pide::plot
