#include "pide/plot/surface_chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "pide/plot/chart_frame.hpp"
#include "pide/plot/svg_document.hpp"
#include "pide/plot/text_format.hpp"

namespace pide::plot {

Projected project(double x, double y, double z, double azimuth_deg, double elevation_deg) {
    const double a = azimuth_deg * std::numbers::pi / 180.0;
    const double e = elevation_deg * std::numbers::pi / 180.0;
    const double away = -x * std::sin(a) + y * std::cos(a);
    return {x * std::cos(a) + y * std::sin(a), z * std::cos(e) + away * std::sin(e),
            away * std::cos(e) - z * std::sin(e)};
}

namespace {

struct Box {
    const SurfaceChart& chart;
    Range h, v, z;
    double scale = 1.0, origin_x = 0.0, origin_y = 0.0;

    Projected raw(double hv, double vv, double zv) const {
        const double X = ((hv - h.lo) / (h.hi - h.lo) - 0.5) * chart.box_h;
        const double Y = ((vv - v.lo) / (v.hi - v.lo) - 0.5) * chart.box_v;
        const double Z = ((zv - z.lo) / (z.hi - z.lo) - 0.5) * chart.box_z;
        return project(X, Y, Z, chart.azimuth_deg, chart.elevation_deg);
    }
    Point screen(double hv, double vv, double zv) const {
        const Projected p = raw(hv, vv, zv);
        return {origin_x + scale * p.right, origin_y - scale * p.up};
    }
    double depth(double hv, double vv, double zv) const { return raw(hv, vv, zv).depth; }
};

Range value_range_of(const SurfaceChart& chart) {
    if (chart.value_range) return *chart.value_range;
    double lo = INFINITY, hi = -INFINITY;
    for (const double value : chart.field.values) {
        if (!std::isfinite(value)) continue;
        lo = std::min(lo, value);
        hi = std::max(hi, value);
    }
    if (lo > hi) return {-1.0, 1.0};
    return nice_linear_range(lo, hi, 6);
}

void fit_box(Box& box, const PlotArea& area) {
    double min_r = INFINITY, max_r = -INFINITY, min_u = INFINITY, max_u = -INFINITY;
    for (const double hv : {box.h.lo, box.h.hi}) {
        for (const double vv : {box.v.lo, box.v.hi}) {
            for (const double zv : {box.z.lo, box.z.hi}) {
                const Projected p = box.raw(hv, vv, zv);
                min_r = std::min(min_r, p.right);
                max_r = std::max(max_r, p.right);
                min_u = std::min(min_u, p.up);
                max_u = std::max(max_u, p.up);
            }
        }
    }
    box.scale = std::min(area.width / (max_r - min_r), area.height / (max_u - min_u));
    box.origin_x = area.left + 0.5 * area.width - box.scale * 0.5 * (min_r + max_r);
    box.origin_y = area.top + 0.5 * area.height + box.scale * 0.5 * (min_u + max_u);
}

void draw_walls(SvgDocument& doc, const Box& box) {
    const Stroke edge{"#999", 0.8, {}};
    const Stroke grid{"#dcdcdc", 0.8, {}};
    const std::array<Point, 4> floor{box.screen(box.h.lo, box.v.lo, box.z.lo), box.screen(box.h.hi, box.v.lo, box.z.lo),
                                     box.screen(box.h.hi, box.v.hi, box.z.lo),
                                     box.screen(box.h.lo, box.v.hi, box.z.lo)};
    const std::array<Point, 4> back{box.screen(box.h.lo, box.v.hi, box.z.lo), box.screen(box.h.hi, box.v.hi, box.z.lo),
                                    box.screen(box.h.hi, box.v.hi, box.z.hi), box.screen(box.h.lo, box.v.hi, box.z.hi)};
    const std::array<Point, 4> side{box.screen(box.h.lo, box.v.lo, box.z.lo), box.screen(box.h.lo, box.v.hi, box.z.lo),
                                    box.screen(box.h.lo, box.v.hi, box.z.hi), box.screen(box.h.lo, box.v.lo, box.z.hi)};
    doc.polygon(floor, "#f4f4f4", &edge);
    doc.polygon(back, "#f8f8f8", &edge);
    doc.polygon(side, "#f8f8f8", &edge);
    for (const double t : linear_ticks(box.h.lo, box.h.hi, 9)) {
        doc.line(box.screen(t, box.v.lo, box.z.lo), box.screen(t, box.v.hi, box.z.lo), grid);
        doc.line(box.screen(t, box.v.hi, box.z.lo), box.screen(t, box.v.hi, box.z.hi), grid);
    }
    for (const double y : linear_ticks(box.v.lo, box.v.hi, 6)) {
        doc.line(box.screen(box.h.lo, y, box.z.lo), box.screen(box.h.hi, y, box.z.lo), grid);
        doc.line(box.screen(box.h.lo, y, box.z.lo), box.screen(box.h.lo, y, box.z.hi), grid);
    }
    for (const double z : linear_ticks(box.z.lo, box.z.hi, 6)) {
        doc.line(box.screen(box.h.lo, box.v.hi, z), box.screen(box.h.hi, box.v.hi, z), grid);
        doc.line(box.screen(box.h.lo, box.v.lo, z), box.screen(box.h.lo, box.v.hi, z), grid);
    }
}

void draw_surface_cells(SvgDocument& doc, const Box& box, const GridField& field, const ColourScale& colours) {
    struct Cell {
        double depth;
        std::size_t h, v;
    };
    // The corners of cell (h, v) in drawing order; a corner with a non-finite value
    // is left out (a triangle on the edge of a triangular domain), fewer than 3: no cell.
    const auto finite_corners = [&](std::size_t h, std::size_t v) {
        std::vector<std::pair<std::size_t, std::size_t>> corners;
        for (const auto& [ch, cv] : {std::pair{h, v}, {h + 1, v}, {h + 1, v + 1}, {h, v + 1}}) {
            if (std::isfinite(field.at(ch, cv))) corners.emplace_back(ch, cv);
        }
        return corners;
    };
    const auto mean_of = [&](const std::vector<std::pair<std::size_t, std::size_t>>& corners) {
        double sum = 0.0;
        for (const auto& [ch, cv] : corners) sum += field.at(ch, cv);
        return sum / static_cast<double>(corners.size());
    };
    std::vector<Cell> cells;
    const auto clamp_z = [&](double value) { return std::clamp(value, box.z.lo, box.z.hi); };
    for (std::size_t h = 0; h + 1 < field.horizontal.size(); ++h) {
        for (std::size_t v = 0; v + 1 < field.vertical.size(); ++v) {
            const auto corners = finite_corners(h, v);
            if (corners.size() < 3) continue;
            const double hc = 0.5 * (field.horizontal[h] + field.horizontal[h + 1]);
            const double vc = 0.5 * (field.vertical[v] + field.vertical[v + 1]);
            cells.push_back({box.depth(hc, vc, clamp_z(mean_of(corners))), h, v});
        }
    }
    std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.depth > b.depth; });
    // Cell outlines give the mesh its shading; below about 5 px per cell they fade, so a
    // long run's narrow cells do not turn grey.
    const double cells_h = static_cast<double>(std::max<std::size_t>(1, field.horizontal.size() - 1));
    const double cell_px = box.scale * box.chart.box_h / cells_h;
    const double opacity = std::clamp(0.55 * cell_px / 5.0, 0.15, 0.55);
    doc.open_group({}, "stroke=\"#2a2a2a\" stroke-width=\"0.3\" stroke-opacity=\"" + compact_number(opacity, 2) +
                           "\" stroke-linejoin=\"round\"");
    std::vector<Point> polygon;
    for (const Cell& c : cells) {
        const auto corners = finite_corners(c.h, c.v);
        polygon.clear();
        for (const auto& [ch, cv] : corners)
            polygon.push_back(box.screen(field.horizontal[ch], field.vertical[cv], clamp_z(field.at(ch, cv))));
        doc.polygon(polygon, colours.colour(mean_of(corners)));
    }
    doc.close_group();
}

void draw_axis_labels(SvgDocument& doc, const Box& box, const SurfaceChart& chart) {
    const Stroke axis{"#444", 1.0, {}};
    TextStyle tick;
    tick.size_px = 11.0;
    const double dv = 0.06 * (box.v.hi - box.v.lo);
    const double dh = 0.035 * (box.h.hi - box.h.lo);
    doc.line(box.screen(box.h.lo, box.v.lo, box.z.lo), box.screen(box.h.hi, box.v.lo, box.z.lo), axis);
    doc.line(box.screen(box.h.hi, box.v.lo, box.z.lo), box.screen(box.h.hi, box.v.hi, box.z.lo), axis);
    doc.line(box.screen(box.h.lo, box.v.lo, box.z.lo), box.screen(box.h.lo, box.v.lo, box.z.hi), axis);

    const std::vector<double> h_ticks = linear_ticks(box.h.lo, box.h.hi, 9);
    tick.anchor = Anchor::middle;
    for (const double t : h_ticks) {
        doc.line(box.screen(t, box.v.lo, box.z.lo), box.screen(t, box.v.lo - 0.5 * dv, box.z.lo), axis);
        Point at = box.screen(t, box.v.lo - dv, box.z.lo);
        // The label at the front corner starts right of it, clear of the value axis' lowest label.
        TextStyle style = tick;
        if (t == box.h.lo) style.anchor = Anchor::start;
        if (t == box.h.lo) at.x = std::max(at.x, box.screen(t, box.v.lo, box.z.lo).x + 3.0);
        doc.text({at.x, at.y + 10.0}, linear_tick_label(t, h_ticks.size() > 1 ? h_ticks[1] - h_ticks[0] : 1.0), style);
    }
    const std::vector<double> v_ticks = linear_ticks(box.v.lo, box.v.hi, 6);
    tick.anchor = Anchor::start;
    for (const double y : v_ticks) {
        doc.line(box.screen(box.h.hi, y, box.z.lo), box.screen(box.h.hi + 0.5 * dh, y, box.z.lo), axis);
        Point at = box.screen(box.h.hi + dh, y, box.z.lo);
        doc.text({at.x + 2.0, at.y + 8.0}, linear_tick_label(y, v_ticks.size() > 1 ? v_ticks[1] - v_ticks[0] : 1.0),
                 tick);
    }
    const std::vector<double> z_ticks = linear_ticks(box.z.lo, box.z.hi, 6);
    tick.anchor = Anchor::end;
    for (const double z : z_ticks) {
        const Point at = box.screen(box.h.lo, box.v.lo, z);
        doc.line(at, {at.x - 5.0, at.y}, axis);
        doc.text({at.x - 7.0, at.y + 4.0}, linear_tick_label(z, z_ticks.size() > 1 ? z_ticks[1] - z_ticks[0] : 1.0),
                 tick);
    }

    TextStyle label;
    label.size_px = 13.0;
    label.anchor = Anchor::middle;
    const Point h_at = box.screen(0.5 * (box.h.lo + box.h.hi), box.v.lo - 3.2 * dv, box.z.lo);
    doc.text({h_at.x, h_at.y + 18.0}, chart.horizontal_label, label);
    const Point v_at = box.screen(box.h.hi + 4.0 * dh, 0.5 * (box.v.lo + box.v.hi), box.z.lo);
    doc.text({v_at.x + 12.0, v_at.y + 14.0}, chart.vertical_label, label);
    const Point z_at = box.screen(box.h.lo, box.v.lo, box.z.hi);
    doc.text({z_at.x, z_at.y - 10.0}, chart.value_label, label);
}

}  // namespace

std::string render_surface(const SurfaceChart& chart) {
    const GridField field = chart.field.thinned(chart.max_cells_horizontal, chart.max_cells_vertical);
    SvgDocument doc(chart.width_px, chart.height_px);
    Box box{chart,
            {field.horizontal.front(), field.horizontal.back()},
            {field.vertical.front(), field.vertical.back()},
            value_range_of(chart)};
    if (!(box.h.hi > box.h.lo)) box.h.hi = box.h.lo + 1.0;
    if (!(box.v.hi > box.v.lo)) box.v.hi = box.v.lo + 1.0;
    const double title_width = title_width_for(doc, 0.5 * chart.width_px);
    const std::size_t extra_lines = std::max<std::size_t>(1, title_lines(chart.title, title_width).size()) - 1;
    const double top = 48.0 + title_line_px * static_cast<double>(extra_lines);
    const PlotArea area{70.0, top, chart.width_px - 230.0, chart.height_px - 62.0 - top};
    fit_box(box, area);

    // Signed values: diverging and symmetric about 0; one-signed values: sequential over the box.
    double lo = INFINITY, hi = -INFINITY;
    for (const double v : field.values) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    const bool signed_values = lo < 0.0 && hi > 0.0;
    const bool diverging = chart.palette == Palette::diverging && signed_values;
    const double magnitude = std::max(std::fabs(box.z.lo), std::fabs(box.z.hi));
    const Palette palette = chart.palette == Palette::diverging && !diverging ? Palette::sequential : chart.palette;
    const ColourScale colours{palette, diverging ? Range{-magnitude, magnitude} : box.z, 0};
    draw_walls(doc, box);
    draw_surface_cells(doc, box, field, colours);
    draw_axis_labels(doc, box, chart);
    draw_colour_bar(doc, {chart.width_px - 110.0, area.top + 20.0, 16.0, area.height - 40.0}, colours,
                    chart.value_label);
    draw_title(doc, chart.title, 0.5 * chart.width_px, 24.0 + title_line_px * static_cast<double>(extra_lines),
               title_width);
    return doc.finish();
}

}  // namespace pide::plot
