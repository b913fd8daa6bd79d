#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "pide/plot/svg_document.hpp"
#include "xml_check.hpp"

using namespace pide::plot;
using pide::plot::test::count_elements;
using pide::plot::test::elements_with_text;
using pide::plot::test::find_elements;
using pide::plot::test::xml_problem;

TEST_CASE("the xml checker itself catches broken documents") {
    CHECK(xml_problem("<svg><g></g><line/></svg>").empty());
    CHECK(!xml_problem("<svg><g></svg>").empty());
    CHECK(!xml_problem("<svg><text>a < b</text></svg>").empty());
    CHECK(!xml_problem("<svg><text>R&D</text></svg>").empty());
    CHECK(!xml_problem("<svg><rect x=\"1/></svg>").empty());
    CHECK(!xml_problem("<svg>").empty());
}

TEST_CASE("an SVG document with every element kind is well formed") {
    SvgDocument doc(400, 300);
    const std::vector<Point> pts{{0, 0}, {10.04, 20.06}, {30, 5}};
    const std::string clip = doc.define_clip_rect(10, 10, 380, 280);
    doc.open_group(clip);
    doc.line({0, 0}, {400, 300}, {"#123456", 1.5, "4 2"});
    doc.polyline(pts, {});
    doc.polygon(pts, "#abc");
    doc.rect(1, 2, 3, 4, "none");
    const Stroke ring{"#0072b2", 1.4, {}};
    doc.circle({7, 8}, 4, "#fff", &ring);
    doc.text({5, 5}, "a < b & \"c\" > 'd'", {});
    doc.text_with_superscript({5, 25}, "10", "-5", {});
    doc.open_group();
    const std::string svg = doc.finish();
    INFO(svg);
    CHECK(xml_problem(svg).empty());
    CHECK(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400\" height=\"300\"") != std::string::npos);
    CHECK(svg.find("a &lt; b &amp; &quot;c&quot; &gt; &apos;d&apos;") != std::string::npos);
    CHECK(svg.find("points=\"0,0 10,20.1 30,5\"") != std::string::npos);
    CHECK(svg.find("clip-path=\"url(#clip0)\"") != std::string::npos);
    CHECK(count_elements(svg, "g") == 2);
    CHECK(count_elements(svg, "text") == 2);
    CHECK(count_elements(svg, "tspan") == 1);
    const auto circles = find_elements(svg, "circle");
    REQUIRE(circles.size() == 1);
    CHECK(circles[0].attribute("cx") == "7");
    CHECK(circles[0].attribute("r") == "4");
    CHECK(circles[0].attribute("stroke") == "#0072b2");
    const auto texts = find_elements(svg, "text");
    REQUIRE(texts.size() == 2);
    CHECK(texts[1].text == "10-5");  // base and superscript
}

TEST_CASE("find_elements reads attributes, text and nested elements") {
    const std::string doc =
        "<svg><g id=\"a\"><text x=\"1\" y=\"2\">t [s]</text><g id=\"b\"/></g><text>x<tspan>2</tspan></text></svg>";
    const auto groups = find_elements(doc, "g");
    REQUIRE(groups.size() == 2);
    CHECK(groups[0].attribute("id") == "a");
    CHECK(groups[0].text == "t [s]");
    CHECK(groups[1].attribute("id") == "b");
    CHECK(groups[1].text.empty());
    CHECK(elements_with_text(doc, "text", "t [s]").size() == 1);
    CHECK(elements_with_text(doc, "text", "x2").size() == 1);
    CHECK(find_elements(doc, "tex").empty());
}

TEST_CASE("degenerate shapes are skipped and bad sizes rejected") {
    SvgDocument doc(10, 10);
    const std::vector<Point> one{{1, 1}};
    doc.polyline(one, {});
    doc.polygon(one, "#000");
    const std::string svg = doc.finish();
    CHECK(count_elements(svg, "polyline") == 0);
    CHECK(count_elements(svg, "polygon") == 0);
    CHECK_THROWS(SvgDocument(0, 10));
    SvgDocument other(5, 5);
    CHECK_THROWS(other.close_group());
}
