// pide/plot/svg_document.hpp - a minimal SVG writer.
//
// Elements are appended to one string in drawing order (later on top).
// Coordinates are pixels, origin top left, printed to 0.1 px; every text
// and attribute value is XML-escaped. finish() closes open groups and the
// root element and returns the document:
//   <svg xmlns=... width=W height=H viewBox="0 0 W H"> elements... </svg>
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace pide::plot {

struct Point {
    double x = 0.0;
    double y = 0.0;
};

struct Stroke {
    std::string colour = "#000";
    double width_px = 1.0;
    std::string dash;  ///< SVG stroke-dasharray, empty for solid
};

enum class Anchor { start, middle, end };

struct TextStyle {
    double size_px = 12.0;
    Anchor anchor = Anchor::start;
    double rotate_deg = 0.0;  ///< about the anchor point
    bool bold = false;
    std::string colour = "#222";
};

class SvgDocument {
public:
    SvgDocument(double width_px, double height_px);

    void line(Point from, Point to, const Stroke& stroke);
    void polyline(std::span<const Point> points, const Stroke& stroke);
    void polygon(std::span<const Point> points, std::string_view fill, const Stroke* outline = nullptr);
    void rect(double x, double y, double width, double height, std::string_view fill, const Stroke* outline = nullptr);
    void circle(Point centre, double radius, std::string_view fill, const Stroke* outline = nullptr);
    void text(Point at, std::string_view content, const TextStyle& style = {});
    /// "base" followed by a raised, smaller "superscript" (10 with exponent -5).
    void text_with_superscript(Point at, std::string_view base, std::string_view superscript,
                               const TextStyle& style = {});
    /// Clip region usable by open_group(clip_id); returns the id.
    std::string define_clip_rect(double x, double y, double width, double height);
    /// extra_attributes is inserted verbatim (trusted, e.g. shape-rendering="crispEdges").
    void open_group(std::string_view clip_id = {}, std::string_view extra_attributes = {});
    void close_group();
    std::string finish();

    double width_px() const { return width_px_; }
    double height_px() const { return height_px_; }

private:
    std::string text_open_tag(Point at, const TextStyle& style) const;

    std::string body_;
    double width_px_;
    double height_px_;
    int open_groups_ = 0;
    int clip_count_ = 0;
};

}  // namespace pide::plot
