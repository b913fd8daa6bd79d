#include "pide/plot/colour_map_chart.hpp"

#include <algorithm>
#include <cmath>

#include "pide/plot/chart_frame.hpp"
#include "pide/plot/text_format.hpp"

namespace pide::plot {

Range colour_map_value_range(const ColourMapChart& chart) {
    if (chart.value_range) return *chart.value_range;
    double lo = INFINITY;
    double hi = -INFINITY;
    for (const double v : chart.field.values) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (lo > hi) return {-1.0, 1.0};
    if (chart.symmetric_range && lo < 0.0 && hi > 0.0) {
        const double m = std::max(std::fabs(lo), std::fabs(hi));
        return Range{-m, m};
    }
    if (chart.symmetric_range) {  // one-signed: from 0 to the extreme value, not symmetric
        if (lo == 0.0 && hi == 0.0) return {-1.0, 1.0};
        return lo >= 0.0 ? Range{0.0, hi} : Range{lo, 0.0};
    }
    if (hi == lo) return {lo - 0.5, hi + 0.5};
    return {lo, hi};
}

Palette colour_map_palette(const ColourMapChart& chart) {
    const Range values = colour_map_value_range(chart);
    const bool one_signed = values.lo >= 0.0 || values.hi <= 0.0;
    return chart.palette == Palette::diverging && one_signed ? Palette::sequential : chart.palette;
}

namespace {

/// The plot area: the colour bar on the right, the title's extra lines above.
PlotArea colour_map_area(const ColourMapChart& chart, const SvgDocument& doc) {
    PlotArea area;
    area.left = 78.0;
    area.width = chart.width_px - area.left - 120.0;
    const double centre = area.left + 0.5 * area.width;
    const std::size_t extra_lines =
        std::max<std::size_t>(1, title_lines(chart.title, title_width_for(doc, centre)).size()) - 1;
    area.top = 46.0 + title_line_px * static_cast<double>(extra_lines);
    area.height = chart.height_px - area.top - 62.0;
    return area;
}

/// The cells, one rectangle per run of equal colour along each column.
void draw_cells(SvgDocument& doc, const ColourMapChart& chart, const Axis& x, const Axis& y,
                const std::vector<double>& h_edges, const std::vector<double>& v_edges, const ColourScale& scale) {
    doc.open_group({}, "shape-rendering=\"crispEdges\"");
    const std::size_t nv = chart.field.vertical.size();
    for (std::size_t h = 0; h < chart.field.horizontal.size(); ++h) {
        const double px0 = x.to_pixel(h_edges[h]);
        const double px1 = x.to_pixel(h_edges[h + 1]);
        std::size_t run_begin = 0;
        while (run_begin < nv) {
            const std::string colour = scale.colour(chart.field.at(h, run_begin));
            std::size_t run_end = run_begin + 1;
            while (run_end < nv && scale.colour(chart.field.at(h, run_end)) == colour) ++run_end;
            const double py_top = y.to_pixel(v_edges[run_end]);
            const double py_bottom = y.to_pixel(v_edges[run_begin]);
            // A little overlap hides hairline seams between neighbouring cells.
            doc.rect(px0, py_top, px1 - px0 + 0.4, py_bottom - py_top + 0.4, colour);
            run_begin = run_end;
        }
    }
    doc.close_group();
}

/// Over each cell: a cross at or above mark_at_or_above, a dashed ring when inconclusive,
/// and the value when the cells are large enough, in an ink that reads on the cell.
void draw_cell_marks(SvgDocument& doc, const ColourMapChart& chart, const PlotArea& area, const Axis& x, const Axis& y,
                     const ColourScale& scale) {
    const std::size_t nv = chart.field.vertical.size();
    const double cell_w = area.width / static_cast<double>(chart.field.horizontal.size());
    const double cell_h = area.height / static_cast<double>(nv);
    for (std::size_t h = 0; h < chart.field.horizontal.size(); ++h) {
        for (std::size_t v = 0; v < nv; ++v) {
            const double value = chart.field.at(h, v);
            const Point centre{x.to_pixel(chart.field.horizontal[h]), y.to_pixel(chart.field.vertical[v])};
            const Rgb fill = palette_colour(scale.palette, scale.fraction(value));
            const double luminance = 0.299 * fill.r + 0.587 * fill.g + 0.114 * fill.b;
            const std::string ink = luminance < 140.0 ? "#fff" : "#111";
            const bool crossed = chart.mark_at_or_above && value >= *chart.mark_at_or_above;
            if (crossed) {
                const double r = 0.36 * std::min(cell_w, cell_h);
                doc.line({centre.x - r, centre.y - r}, {centre.x + r, centre.y + r}, {ink, 1.2, {}});
                doc.line({centre.x - r, centre.y + r}, {centre.x + r, centre.y - r}, {ink, 1.2, {}});
            }
            const std::size_t cell = h * nv + v;
            const bool inconclusive = cell < chart.inconclusive.size() && chart.inconclusive[cell];
            if (inconclusive) {
                const Stroke ring{ink, 1.4, "2 2"};
                doc.circle(centre, 0.42 * std::min(cell_w, cell_h), "none", &ring);
            }
            if (chart.annotate_values && cell_w >= 38.0 && cell_h >= 16.0) {
                TextStyle style;
                style.size_px = 10.0;
                style.anchor = Anchor::middle;
                style.colour = ink;
                const std::string text = compact_number(value, 3) + (inconclusive ? "?" : "");
                // Centred in the cell, on a patch of the cell's own colour over the cross.
                const double text_w = text_width_px(text, style.size_px);
                if (crossed || inconclusive)
                    doc.rect(centre.x - 0.5 * text_w - 1.0, centre.y - 6.5, text_w + 2.0, 11.0, to_hex(fill));
                doc.text({centre.x, centre.y + 3.5}, text, style);
            }
        }
    }
}

void draw_marker_lines(SvgDocument& doc, const ColourMapChart& chart, const PlotArea& area, const Axis& x) {
    for (const MarkerLine& m : chart.markers) {
        const double px = x.to_pixel(m.x);
        doc.line({px, area.top}, {px, area.bottom()}, {m.colour, 1.2, "6 4"});
        if (!m.label.empty()) {
            TextStyle style;
            style.size_px = 11.0;
            style.colour = m.colour;
            doc.text({px + 4.0, area.top + 14.0}, m.label, style);
        }
    }
}

}  // namespace

std::string render_colour_map(const ColourMapChart& chart) {
    chart.field.validate();
    SvgDocument doc(chart.width_px, chart.height_px);
    const PlotArea area = colour_map_area(chart, doc);
    const std::vector<double> h_edges = cell_edges(chart.field.horizontal);
    const std::vector<double> v_edges = cell_edges(chart.field.vertical);
    const Axis x{{h_edges.front(), h_edges.back()}, Scale::linear, area.left, area.right()};
    const Axis y{{v_edges.front(), v_edges.back()}, Scale::linear, area.bottom(), area.top};
    const Range values = colour_map_value_range(chart);
    const ColourScale scale{colour_map_palette(chart), values, chart.levels, chart.mapping, chart.linear_below};
    draw_cells(doc, chart, x, y, h_edges, v_edges, scale);
    draw_cell_marks(doc, chart, area, x, y, scale);
    draw_marker_lines(doc, chart, area, x);
    draw_axes(doc, area, x, y, {chart.title, chart.horizontal_label, chart.vertical_label}, false);
    draw_colour_bar(doc, {area.right() + 22.0, area.top, 18.0, area.height}, scale, chart.value_label);
    return doc.finish();
}

}  // namespace pide::plot
