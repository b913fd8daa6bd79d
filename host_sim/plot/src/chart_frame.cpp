#include "pide/plot/chart_frame.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pide/plot/text_format.hpp"

namespace pide::plot {

namespace {

const Stroke grid_stroke{"#e3e3e3", 1.0, {}};
const Stroke frame_stroke{"#444", 1.0, {}};
const Stroke tick_stroke{"#444", 1.0, {}};
constexpr double tick_length_px = 5.0;
constexpr double label_size_px = 12.0;

double tick_step(const std::vector<double>& ticks) { return ticks.size() >= 2 ? ticks[1] - ticks[0] : 1.0; }

/// Draws one tick label and returns its rough width (text_width_px).
double draw_tick_label(SvgDocument& doc, Point at, double value, Scale scale, double step, Anchor anchor) {
    TextStyle style;
    style.size_px = label_size_px;
    style.anchor = anchor;
    if (scale == Scale::log10) {
        const long exponent = std::lround(std::log10(value));
        if (exponent == 0) {
            doc.text(at, "1", style);
            return text_width_px("1", label_size_px);
        }
        doc.text_with_superscript(at, "10", std::to_string(exponent), style);
        return text_width_px("10", label_size_px) + text_width_px(std::to_string(exponent), 0.75 * label_size_px);
    }
    const std::string text = linear_tick_label(value, step);
    doc.text(at, text, style);
    return text_width_px(text, label_size_px);
}

std::vector<double> minor_log_ticks(const Axis& axis) {
    std::vector<double> minor;
    const double decades = std::log10(axis.data.hi) - std::log10(axis.data.lo);
    if (decades > 6.0) return minor;
    for (double decade = std::pow(10.0, std::floor(std::log10(axis.data.lo))); decade < axis.data.hi; decade *= 10.0) {
        for (int m = 2; m <= 9; ++m) {
            const double v = m * decade;
            if (v > axis.data.lo && v < axis.data.hi) minor.push_back(v);
        }
    }
    return minor;
}

/// Ticks of a signed-log colour bar: 0 and +-10^k for the decades between
/// the linear part and the range's ends, every stride decades (at most 4 per side).
std::vector<double> signed_log_ticks(const ColourScale& scale) {
    std::vector<double> ticks{0.0};
    const double top = std::max(std::fabs(scale.values.lo), std::fabs(scale.values.hi));
    if (!(top > 0.0)) return ticks;
    const auto first = static_cast<long>(std::ceil(std::log10(scale.linear_below) - 1e-9));
    const auto last = static_cast<long>(std::floor(std::log10(top) + 1e-9));
    if (last < first) return ticks;
    const long stride = std::max(1L, (last - first + 4) / 4);
    for (long k = last; k >= first; k -= stride) {
        const double v = std::pow(10.0, static_cast<double>(k));
        if (v <= scale.values.hi) ticks.push_back(v);
        if (-v >= scale.values.lo) ticks.push_back(-v);
    }
    std::sort(ticks.begin(), ticks.end());
    return ticks;
}

/// Draws a signed decade label (-10^k, 1, 10^k) and returns its rough width.
double draw_decade_label(SvgDocument& doc, Point at, double value, const TextStyle& style) {
    if (value == 0.0) {
        doc.text(at, "0", style);
        return text_width_px("0", style.size_px);
    }
    const long exponent = std::lround(std::log10(std::fabs(value)));
    const std::string sign = value < 0.0 ? "-" : "";
    if (exponent == 0) {
        doc.text(at, sign + "1", style);
        return text_width_px(sign + "1", style.size_px);
    }
    doc.text_with_superscript(at, sign + "10", std::to_string(exponent), style);
    return text_width_px(sign + "10", style.size_px) + text_width_px(std::to_string(exponent), 0.75 * style.size_px);
}

}  // namespace

double text_width_px(const std::string& text, double size_px) {
    std::size_t characters = 0;  // UTF-8: continuation bytes 10xxxxxx do not start a character
    for (const char ch : text) characters += (static_cast<unsigned char>(ch) & 0xC0u) != 0x80u ? 1 : 0;
    return 0.6 * size_px * static_cast<double>(characters);
}

std::vector<std::string> title_lines(const std::string& title, double max_width_px) {
    std::vector<std::string> lines;
    std::istringstream words(title);
    std::string line;
    for (std::string word; words >> word;) {
        const std::string longer = line.empty() ? word : line + " " + word;
        if (!line.empty() && text_width_px(longer, title_size_px) > max_width_px) {
            // Prefer the last "; " of the line when it keeps at least half of the width.
            const auto semicolon = line.rfind("; ");
            if (semicolon != std::string::npos &&
                text_width_px(line.substr(0, semicolon + 1), title_size_px) >= 0.5 * max_width_px) {
                lines.push_back(line.substr(0, semicolon + 1));
                line = line.substr(semicolon + 2) + " " + word;
            } else {
                lines.push_back(line);
                line = word;
            }
        } else {
            line = longer;
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

std::size_t draw_title(SvgDocument& doc, const std::string& title, double centre_x, double last_baseline_y,
                       double max_width_px) {
    const std::vector<std::string> lines = title_lines(title, max_width_px);
    TextStyle style;
    style.size_px = title_size_px;
    style.bold = true;
    style.anchor = Anchor::middle;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const double y = last_baseline_y - static_cast<double>(lines.size() - 1 - i) * title_line_px;
        doc.text({centre_x, y}, lines[i], style);
    }
    return lines.size();
}

double title_width_for(const SvgDocument& doc, double centre_x) {
    return 2.0 * std::max(0.0, std::min(centre_x, doc.width_px() - centre_x) - 10.0);
}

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
        draw_tick_label(doc, {px, area.bottom() + tick_length_px + label_size_px + 2.0}, v, x.scale, tick_step(x_ticks),
                        Anchor::middle);
    }
    double widest_y_label = 0.0;
    for (const double v : y_ticks) {
        const double py = y.to_pixel(v);
        doc.line({area.left - tick_length_px, py}, {area.left, py}, tick_stroke);
        widest_y_label = std::max(widest_y_label, draw_tick_label(doc, {area.left - tick_length_px - 3.0, py + 4.0}, v,
                                                                  y.scale, tick_step(y_ticks), Anchor::end));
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
        // Left of the widest tick label (rotated text extends about one ascent to the left of x).
        const double x_at =
            std::max(14.0, std::min(area.left - 52.0, area.left - tick_length_px - 3.0 - widest_y_label - 6.0));
        doc.text({x_at, area.top + 0.5 * area.height}, labels.y_label, rotated);
    }
    const double centre = area.left + 0.5 * area.width;
    draw_title(doc, labels.title, centre, area.top - 14.0, title_width_for(doc, centre));
}

void draw_colour_bar(SvgDocument& doc, const PlotArea& bar, const ColourScale& scale, const std::string& label) {
    constexpr int bands = 64;
    const double band_height = bar.height / bands;
    doc.open_group({}, "shape-rendering=\"crispEdges\"");
    for (int k = 0; k < bands; ++k) {
        const double fraction = (k + 0.5) / bands;
        doc.rect(bar.left, bar.bottom() - (k + 1) * band_height, bar.width, band_height + 0.3,
                 to_hex(palette_colour(scale.palette, fraction)));
    }
    doc.close_group();
    doc.rect(bar.left, bar.top, bar.width, bar.height, "none", &frame_stroke);
    const auto pixel_of = [&](double v) { return bar.bottom() - scale.position(v) * bar.height; };
    TextStyle style;
    style.size_px = 11.0;
    double widest = 0.0;
    if (scale.mapping == ValueMapping::signed_log) {
        // From 0 outwards, a decade label closer than min_gap to the previous one is left out.
        constexpr double min_gap = 15.0;
        std::vector<double> kept;
        for (const double v : signed_log_ticks(scale)) {
            if (v != 0.0 && std::fabs(pixel_of(v) - pixel_of(0.0)) < min_gap) continue;
            kept.push_back(v);
        }
        std::vector<double> spaced;
        for (const int side : {-1, 1}) {
            double last = pixel_of(0.0);
            for (std::size_t i = 0; i < kept.size(); ++i) {
                const double v = side > 0 ? kept[i] : kept[kept.size() - 1 - i];
                if (v * side <= 0.0) continue;
                if (std::fabs(pixel_of(v) - last) < min_gap) continue;
                spaced.push_back(v);
                last = pixel_of(v);
            }
        }
        spaced.push_back(0.0);
        for (const double v : spaced) {
            const double py = pixel_of(v);
            doc.line({bar.right(), py}, {bar.right() + 4.0, py}, tick_stroke);
            widest = std::max(widest, draw_decade_label(doc, {bar.right() + 6.0, py + 4.0}, v, style));
        }
    } else {
        const std::vector<double> ticks = linear_ticks(scale.values.lo, scale.values.hi, 7);
        for (const double v : ticks) {
            const double py = pixel_of(v);
            const std::string text = linear_tick_label(v, tick_step(ticks));
            doc.line({bar.right(), py}, {bar.right() + 4.0, py}, tick_stroke);
            doc.text({bar.right() + 6.0, py + 4.0}, text, style);
            widest = std::max(widest, text_width_px(text, style.size_px));
        }
    }
    if (!label.empty()) {
        TextStyle title;
        title.size_px = 12.0;
        title.anchor = Anchor::middle;
        title.rotate_deg = -90.0;
        doc.text({bar.right() + 6.0 + widest + 16.0, bar.top + 0.5 * bar.height}, label, title);
    }
}

}  // namespace pide::plot
