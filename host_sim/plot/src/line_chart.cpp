#include "pide/plot/line_chart.hpp"

#include <algorithm>
#include <stdexcept>

#include "pide/plot/chart_frame.hpp"
#include "pide/plot/decimate.hpp"

namespace pide::plot {

namespace {

constexpr const char* default_colours[] = {"#1f5fa8", "#d0622a", "#2f9a4c", "#8a3fa0", "#b8860b", "#555555"};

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

}  // namespace

std::string render_line_chart(const LineChart& chart) {
    for (const Series& s : chart.series) {
        if (s.x.size() != s.y.size()) throw std::invalid_argument("series '" + s.label + "': x and y sizes differ");
    }
    SvgDocument doc(chart.width_px, chart.height_px);
    const bool has_legend =
        std::any_of(chart.series.begin(), chart.series.end(), [](const Series& s) { return !s.label.empty(); });
    PlotArea area;
    area.left = 78.0;
    area.top = 46.0;
    std::size_t longest_label = 0;
    for (const Series& s : chart.series) longest_label = std::max(longest_label, s.label.size());
    // Legend: 26 px sample line, 6 px gap, about 0.6 em per character at 12 px.
    const double legend_px = has_legend ? 16.0 + 32.0 + 7.2 * static_cast<double>(longest_label) + 12.0 : 28.0;
    area.width = chart.width_px - area.left - legend_px;
    area.height = chart.height_px - area.top - 62.0;

    const Axis x{chart.x_range.value_or(default_x_range(chart)), Scale::linear, area.left, area.right()};
    const Axis y{chart.y_range.value_or(default_y_range(chart)), chart.y_scale, area.bottom(), area.top};
    draw_axes(doc, area, x, y, {chart.title, chart.x_label, chart.y_label});

    const std::string clip = doc.define_clip_rect(area.left, area.top, area.width, area.height);
    doc.open_group(clip);
    std::size_t colour_index = 0;
    std::vector<std::string> colours;
    for (const Series& s : chart.series) {
        std::string colour = s.colour;
        if (colour.empty()) colour = default_colours[colour_index++ % std::size(default_colours)];
        colours.push_back(colour);
        std::vector<Point> pixels;
        pixels.reserve(s.x.size());
        for (std::size_t i = 0; i < s.x.size(); ++i) pixels.push_back({x.to_pixel(s.x[i]), y.to_pixel(s.y[i])});
        const std::vector<Point> thin = decimate_by_column(pixels, 1.0);
        doc.polyline(thin, {colour, s.width_px, s.dash});
    }
    for (const MarkerLine& m : chart.markers) {
        const double px = x.to_pixel(m.x);
        doc.line({px, area.top}, {px, area.bottom()}, {m.colour, 1.2, "6 4"});
    }
    doc.close_group();
    for (const MarkerLine& m : chart.markers) {
        if (m.label.empty()) continue;
        TextStyle style;
        style.size_px = 11.0;
        style.colour = m.colour;
        doc.text({x.to_pixel(m.x) + 4.0, area.top + 14.0}, m.label, style);
    }

    if (has_legend) {
        double row_y = area.top + 14.0;
        const double legend_x = area.right() + 16.0;
        for (std::size_t i = 0; i < chart.series.size(); ++i) {
            if (chart.series[i].label.empty()) continue;
            doc.line({legend_x, row_y - 4.0}, {legend_x + 26.0, row_y - 4.0},
                     {colours[i], 2.2, chart.series[i].dash});
            TextStyle style;
            style.size_px = 12.0;
            doc.text({legend_x + 32.0, row_y}, chart.series[i].label, style);
            row_y += 20.0;
        }
    }
    return doc.finish();
}

}  // namespace pide::plot
