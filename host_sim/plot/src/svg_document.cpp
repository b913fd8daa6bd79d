#include "pide/plot/svg_document.hpp"

#include <stdexcept>

#include "pide/plot/text_format.hpp"

namespace pide::plot {

namespace {

std::string stroke_attributes(const Stroke& stroke) {
    std::string out =
        " stroke=\"" + escape_xml(stroke.colour) + "\" stroke-width=\"" + compact_number(stroke.width_px, 3) + "\"";
    if (!stroke.dash.empty()) out += " stroke-dasharray=\"" + escape_xml(stroke.dash) + "\"";
    return out;
}

std::string points_attribute(std::span<const Point> points) {
    std::string out;
    out.reserve(points.size() * 12);
    for (const Point& p : points) {
        if (!out.empty()) out += ' ';
        out += coordinate(p.x);
        out += ',';
        out += coordinate(p.y);
    }
    return out;
}

}  // namespace

SvgDocument::SvgDocument(double width_px, double height_px) : width_px_(width_px), height_px_(height_px) {
    if (!(width_px > 0.0) || !(height_px > 0.0)) throw std::invalid_argument("SVG size must be positive");
}

void SvgDocument::line(Point from, Point to, const Stroke& stroke) {
    body_ += "<line x1=\"" + coordinate(from.x) + "\" y1=\"" + coordinate(from.y) + "\" x2=\"" + coordinate(to.x) +
             "\" y2=\"" + coordinate(to.y) + "\"" + stroke_attributes(stroke) + "/>\n";
}

void SvgDocument::polyline(std::span<const Point> points, const Stroke& stroke) {
    if (points.size() < 2) return;
    body_ += "<polyline fill=\"none\" stroke-linejoin=\"round\"" + stroke_attributes(stroke) + " points=\"" +
             points_attribute(points) + "\"/>\n";
}

void SvgDocument::polygon(std::span<const Point> points, std::string_view fill, const Stroke* outline) {
    if (points.size() < 3) return;
    body_ += "<polygon fill=\"" + escape_xml(fill) + "\"";
    if (outline != nullptr) body_ += stroke_attributes(*outline) + " stroke-linejoin=\"round\"";
    body_ += " points=\"" + points_attribute(points) + "\"/>\n";
}

void SvgDocument::rect(double x, double y, double width, double height, std::string_view fill, const Stroke* outline) {
    body_ += "<rect x=\"" + coordinate(x) + "\" y=\"" + coordinate(y) + "\" width=\"" + coordinate(width) +
             "\" height=\"" + coordinate(height) + "\" fill=\"" + escape_xml(fill) + "\"";
    if (outline != nullptr) body_ += stroke_attributes(*outline);
    body_ += "/>\n";
}

void SvgDocument::circle(Point centre, double radius, std::string_view fill, const Stroke* outline) {
    body_ += "<circle cx=\"" + coordinate(centre.x) + "\" cy=\"" + coordinate(centre.y) + "\" r=\"" +
             coordinate(radius) + "\" fill=\"" + escape_xml(fill) + "\"";
    if (outline != nullptr) body_ += stroke_attributes(*outline);
    body_ += "/>\n";
}

std::string SvgDocument::text_open_tag(Point at, const TextStyle& style) const {
    static constexpr const char* anchors[] = {"start", "middle", "end"};
    std::string tag = "<text x=\"" + coordinate(at.x) + "\" y=\"" + coordinate(at.y) + "\" font-size=\"" +
                      compact_number(style.size_px, 3) + "\" text-anchor=\"" + anchors[static_cast<int>(style.anchor)] +
                      "\" fill=\"" + escape_xml(style.colour) + "\"";
    if (style.bold) tag += " font-weight=\"bold\"";
    if (style.rotate_deg != 0.0) {
        tag += " transform=\"rotate(" + compact_number(style.rotate_deg, 4) + " " + coordinate(at.x) + " " +
               coordinate(at.y) + ")\"";
    }
    return tag + ">";
}

void SvgDocument::text(Point at, std::string_view content, const TextStyle& style) {
    body_ += text_open_tag(at, style) + escape_xml(content) + "</text>\n";
}

void SvgDocument::text_with_superscript(Point at, std::string_view base, std::string_view superscript,
                                        const TextStyle& style) {
    body_ += text_open_tag(at, style) + escape_xml(base) + "<tspan dy=\"" + coordinate(-0.45 * style.size_px) +
             "\" font-size=\"" + compact_number(0.75 * style.size_px, 3) + "\">" + escape_xml(superscript) +
             "</tspan></text>\n";
}

std::string SvgDocument::define_clip_rect(double x, double y, double width, double height) {
    const std::string id = "clip" + std::to_string(clip_count_++);
    body_ += "<clipPath id=\"" + id + "\"><rect x=\"" + coordinate(x) + "\" y=\"" + coordinate(y) + "\" width=\"" +
             coordinate(width) + "\" height=\"" + coordinate(height) + "\"/></clipPath>\n";
    return id;
}

void SvgDocument::open_group(std::string_view clip_id, std::string_view extra_attributes) {
    body_ += "<g";
    if (!clip_id.empty()) body_ += " clip-path=\"url(#" + escape_xml(clip_id) + ")\"";
    if (!extra_attributes.empty()) {
        body_ += ' ';
        body_ += extra_attributes;
    }
    body_ += ">\n";
    ++open_groups_;
}

void SvgDocument::close_group() {
    if (open_groups_ == 0) throw std::logic_error("close_group without open_group");
    body_ += "</g>\n";
    --open_groups_;
}

std::string SvgDocument::finish() {
    while (open_groups_ > 0) close_group();
    const std::string w = coordinate(width_px_);
    const std::string h = coordinate(height_px_);
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w +
           "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
           "\" font-family=\"Helvetica, Arial, sans-serif\">\n<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h +
           "\" fill=\"#fff\"/>\n" + body_ + "</svg>\n";
}

}  // namespace pide::plot
