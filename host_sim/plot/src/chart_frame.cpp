#include "pide/plot/chart_frame.hpp"

#include <cmath>

#include "pide/plot/text_format.hpp"

namespace pide::plot {

namespace {

const Stroke grid_stroke{"#e3e3e3", 1.0, {}};
const Stroke frame_stroke{"#444", 1.0, {}};
const Stroke tick_stroke{"#444", 1.0, {}};
constexpr double tick_length_px = 5.0;
constexpr double label_size_px = 12.0;

double tick_step(const std::vector<double>& ticks) { return ticks.size() >= 2 ? ticks[1] - ticks[0] : 1.0; }

void draw_tick_label(SvgDocument& doc, Point at, double value, Scale scale, double step, Anchor anchor) {
    TextStyle style;
    style.size_px = label_size_px;
    style.anchor = anchor;
    if (scale == Scale::log10) {
        const long exponent = std::lround(std::log10(value));
        if (exponent == 0) {
            doc.text(at, "1", style);
        } else {
            doc.text_with_superscript(at, "10", std::to_string(exponent), style);
        }
    } else {
        doc.text(at, linear_tick_label(value, step), style);
    }
}

std::vector<double> minor_log_ticks(const Axis& axis) {
    std::vector<double> minor;
    const double decades = std::log10(axis.data.hi) - std::log10(axis.data.lo);
    if (decades > 6.0) return minor;
    for (double decade = std::pow(10.0, std::floor(std::log10(axis.data.lo))); decade < axis.data.hi;
         decade *= 10.0) {
        for (int m = 2; m <= 9; ++m) {
            const double v = m * decade;
            if (v > axis.data.lo && v < axis.data.hi) minor.push_back(v);
        }
    }
    return minor;
}

}  // namespace

std::string linear_tick_label(double value, double step) {
    if (std::fabs(value) < 1e-9 * std::fabs(step)) return "0";
    return compact_number(value, 6);
}

void draw_axes(SvgDocument& doc, const PlotArea& area, const Axis& x, const Axis& y, const AxesLabels& labels,
               bool grid_lines) {
    const std::vector<double> x_ticks = x.ticks(9);
    const std::vector<double> y_ticks = y.ticks(y.scale == Scale::log10 ? 9 : 7);
    for (const double v : grid_lines ? x_ticks : std::vector<double>{}) {
        const double px = x.to_pixel(v);
        doc.line({px, area.top}, {px, area.bottom()}, grid_stroke);
    }
    for (const double v : grid_lines ? y_ticks : std::vector<double>{}) {
        const double py = y.to_pixel(v);
        doc.line({area.left, py}, {area.right(), py}, grid_stroke);
    }
    doc.rect(area.left, area.top, area.width, area.height, "none", &frame_stroke);

    for (const double v : x_ticks) {
        const double px = x.to_pixel(v);
        doc.line({px, area.bottom()}, {px, area.bottom() + tick_length_px}, tick_stroke);
        draw_tick_label(doc, {px, area.bottom() + tick_length_px + label_size_px + 2.0}, v, x.scale,
                        tick_step(x_ticks), Anchor::middle);
    }
    for (const double v : y_ticks) {
        const double py = y.to_pixel(v);
        doc.line({area.left - tick_length_px, py}, {area.left, py}, tick_stroke);
        draw_tick_label(doc, {area.left - tick_length_px - 3.0, py + 4.0}, v, y.scale, tick_step(y_ticks),
                        Anchor::end);
    }
    if (y.scale == Scale::log10) {
        for (const double v : minor_log_ticks(y)) {
            const double py = y.to_pixel(v);
            doc.line({area.left - 0.6 * tick_length_px, py}, {area.left, py}, tick_stroke);
        }
    }
    if (x.scale == Scale::log10) {
        for (const double v : minor_log_ticks(x)) {
            const double px = x.to_pixel(v);
            doc.line({px, area.bottom()}, {px, area.bottom() + 0.6 * tick_length_px}, tick_stroke);
        }
    }

    TextStyle axis_label;
    axis_label.size_px = 13.0;
    axis_label.anchor = Anchor::middle;
    if (!labels.x_label.empty()) {
        doc.text({area.left + 0.5 * area.width, area.bottom() + 40.0}, labels.x_label, axis_label);
    }
    if (!labels.y_label.empty()) {
        TextStyle rotated = axis_label;
        rotated.rotate_deg = -90.0;
        doc.text({area.left - 52.0, area.top + 0.5 * area.height}, labels.y_label, rotated);
    }
    if (!labels.title.empty()) {
        TextStyle title;
        title.size_px = 15.0;
        title.bold = true;
        title.anchor = Anchor::middle;
        doc.text({area.left + 0.5 * area.width, area.top - 14.0}, labels.title, title);
    }
}

void draw_colour_bar(SvgDocument& doc, const PlotArea& bar, const ColourScale& scale, const std::string& label) {
    constexpr int bands = 64;
    const double band_height = bar.height / bands;
    doc.open_group({}, "shape-rendering=\"crispEdges\"");
    for (int k = 0; k < bands; ++k) {
        const double fraction = (k + 0.5) / bands;
        const double value = scale.values.lo + fraction * (scale.values.hi - scale.values.lo);
        ColourScale continuous = scale;
        continuous.levels = 0;
        doc.rect(bar.left, bar.bottom() - (k + 1) * band_height, bar.width, band_height + 0.3,
                 continuous.colour(value));
    }
    doc.close_group();
    doc.rect(bar.left, bar.top, bar.width, bar.height, "none", &frame_stroke);
    const Axis axis{scale.values, Scale::linear, bar.bottom(), bar.top};
    const std::vector<double> ticks = axis.ticks(7);
    TextStyle style;
    style.size_px = 11.0;
    for (const double v : ticks) {
        const double py = axis.to_pixel(v);
        doc.line({bar.right(), py}, {bar.right() + 4.0, py}, tick_stroke);
        doc.text({bar.right() + 6.0, py + 4.0}, linear_tick_label(v, tick_step(ticks)), style);
    }
    if (!label.empty()) {
        TextStyle title;
        title.size_px = 12.0;
        title.anchor = Anchor::middle;
        doc.text({bar.left + 0.5 * bar.width, bar.top - 8.0}, label, title);
    }
}

}  // namespace pide::plot
