#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <stdexcept>
#include <numbers>
#include <string>
#include <vector>

#include "pide/plot/chart_frame.hpp"
#include "pide/plot/colour_map_chart.hpp"
#include "pide/plot/line_chart.hpp"
#include "pide/plot/surface_chart.hpp"
#include "xml_check.hpp"

using namespace pide::plot;
using pide::plot::test::count_elements;
using pide::plot::test::elements_with_text;
using pide::plot::test::find_elements;
using pide::plot::test::xml_problem;
using pide::plot::test::XmlElement;

namespace {

GridField travelling_wave(std::size_t nt, std::size_t nx, double t_end) {
    GridField f;
    for (std::size_t i = 0; i < nt; ++i)
        f.horizontal.push_back(t_end * static_cast<double>(i) / static_cast<double>(nt - 1));
    for (std::size_t j = 0; j < nx; ++j) f.vertical.push_back(static_cast<double>(j) / static_cast<double>(nx - 1));
    for (const double t : f.horizontal) {
        for (const double x : f.vertical)
            f.values.push_back(std::exp(0.2 * t) * std::sin(2.0 * std::numbers::pi * (x - t)));
    }
    return f;
}

/// The labels of a u(x,t) chart, moved in: GCC 12 at -O3 reports a false
/// -Wrestrict for the assignment of a one-letter literal to a std::string.
template <class FieldChart>
void label_field_chart(FieldChart& chart) {
    chart.title = std::string("u(x,t)");
    chart.horizontal_label = std::string("t");
    chart.vertical_label = std::string("x");
    chart.value_label = std::string("u");
}

std::size_t point_count(const XmlElement& polygon) {
    const std::string points = polygon.attribute("points");
    return points.empty() ? 0 : static_cast<std::size_t>(std::count(points.begin(), points.end(), ' ')) + 1;
}

double number_attribute(const XmlElement& e, const std::string& key) { return std::stod(e.attribute(key)); }

}  // namespace

TEST_CASE("a long log-scale line chart stays small and well formed") {
    LineChart chart;
    chart.title = "||u(t)|| <open loop> & more";
    chart.x_label = "t [s]";
    chart.y_label = "||u||";
    chart.y_scale = Scale::log10;
    Series s;
    s.label = "case (i)";
    for (int k = 0; k <= 30000; ++k) {
        const double t = 0.001 * k;
        s.x.push_back(t);
        s.y.push_back(k == 20000 ? 0.0 : std::exp(-t) * (1.0 + 0.5 * std::sin(40.0 * t)));
    }
    chart.series.push_back(s);
    s.label = "case (ii)";
    for (double& y : s.y) y *= 3.0;
    chart.series.push_back(s);
    chart.markers.push_back({4.0, "t_F = 4", "#b03030"});
    const std::string svg = render_line_chart(chart);
    CHECK(xml_problem(svg).empty());
    CHECK(svg.size() < 120000);
    CHECK(count_elements(svg, "polyline") == 2);
    CHECK(svg.find("&lt;open loop&gt; &amp; more") != std::string::npos);
    CHECK(svg.find("t_F = 4") != std::string::npos);
    CHECK(svg.find("case (ii)") != std::string::npos);
    CHECK(count_elements(svg, "tspan") >= 3);  // decade labels 10^k
}

TEST_CASE("line chart rejects series of unequal length") {
    LineChart chart;
    chart.series.push_back({{0.0, 1.0}, {1.0}, "bad", {}, 1.0, {}});
    CHECK_THROWS_AS(render_line_chart(chart), std::invalid_argument);
}

TEST_CASE("colour map of a field is well formed, merges cells and has a colour bar") {
    ColourMapChart chart;
    label_field_chart(chart);
    chart.field = travelling_wave(241, 101, 12.0);
    chart.markers.push_back({4.0, "t_F", "#000"});
    const Range r = colour_map_value_range(chart);
    CHECK(r.lo == doctest::Approx(-r.hi));
    CHECK(r.hi == doctest::Approx(std::exp(0.2 * 12.0)).epsilon(1e-3));
    const std::string svg = render_colour_map(chart);
    CHECK(xml_problem(svg).empty());
    const std::size_t rects = count_elements(svg, "rect");
    CHECK(rects > 241);            // every time column has at least one run
    CHECK(rects < 241 * 101 / 2);  // runs of equal colour were merged
    CHECK(svg.size() < 1500000);
}

namespace {

/// A sweep heatmap's settings on 3 x 2 cells, two of them at or above the threshold 1.
ColourMapChart sweep_style_chart() {
    ColourMapChart chart;
    chart.palette = Palette::sequential;
    chart.symmetric_range = false;
    chart.mark_at_or_above = 1.0;
    chart.annotate_values = true;
    chart.field.horizontal = {-0.2, 0.0, 0.2};
    chart.field.vertical = {-0.1, 0.1};
    chart.field.values = {0.5, 0.9, 0.7, 1.2, 1.0, 0.3};
    return chart;
}

}  // namespace

TEST_CASE("sweep style colour map marks cells at or above a threshold") {
    const ColourMapChart chart = sweep_style_chart();
    const std::string svg = render_colour_map(chart);
    CHECK(xml_problem(svg).empty());
    CHECK(count_elements(svg, "line") >= 4);  // two crosses of two strokes
    CHECK(svg.find(">1.2<") != std::string::npos);
    CHECK(colour_map_value_range(chart).lo == 0.3);
    CHECK(colour_map_value_range(chart).hi == 1.2);
}

TEST_CASE("surface projection is a rotation") {
    for (const double az : {0.0, 28.0, -60.0}) {
        for (const double el : {0.0, 26.0, 80.0}) {
            const Projected p = project(0.3, -0.7, 0.45, az, el);
            CHECK(p.right * p.right + p.up * p.up + p.depth * p.depth ==
                  doctest::Approx(0.3 * 0.3 + 0.7 * 0.7 + 0.45 * 0.45));
        }
    }
    const Projected front = project(1.0, 2.0, 3.0, 0.0, 0.0);
    CHECK(front.right == doctest::Approx(1.0));
    CHECK(front.up == doctest::Approx(3.0));
    CHECK(front.depth == doctest::Approx(2.0));
    const Projected above = project(1.0, 2.0, 3.0, 0.0, 90.0);
    CHECK(above.up == doctest::Approx(2.0));
    CHECK(above.depth == doctest::Approx(-3.0));
}

TEST_CASE("surface chart is well formed with one polygon per thinned cell") {
    SurfaceChart chart;
    label_field_chart(chart);
    chart.field = travelling_wave(301, 101, 30.0);
    chart.max_cells_horizontal = 61;
    chart.max_cells_vertical = 21;
    const std::string svg = render_surface(chart);
    CHECK(xml_problem(svg).empty());
    const GridField thin = chart.field.thinned(61, 21);
    const std::size_t cells = (thin.horizontal.size() - 1) * (thin.vertical.size() - 1);
    CHECK(count_elements(svg, "polygon") == cells + 3);  // plus floor and two walls
    CHECK(svg.size() < 600000);
}

TEST_CASE("line chart: axis labels with units, a dash pattern and symbols per series, legend samples") {
    LineChart chart;
    chart.title = "U(t) under delay mismatch";
    chart.x_label = "t [s]";
    chart.y_label = "U(t) [-]";
    for (std::size_t k = 0; k < 3; ++k) {
        Series s;
        s.label = "run " + std::to_string(k);
        for (int i = 0; i <= 1000; ++i) {
            s.x.push_back(0.01 * i);
            s.y.push_back(std::sin(0.01 * i + static_cast<double>(k)));
        }
        apply_series_style(s, k);
        chart.series.push_back(s);
    }
    const std::string svg = render_line_chart(chart);
    CHECK(xml_problem(svg).empty());
    CHECK(elements_with_text(svg, "text", "t [s]").size() == 1);
    const auto y_label = elements_with_text(svg, "text", "U(t) [-]");
    REQUIRE(y_label.size() == 1);
    CHECK(y_label[0].attribute("transform").rfind("rotate(-90 ", 0) == 0);

    const auto polylines = find_elements(svg, "polyline");
    REQUIRE(polylines.size() == 3);
    CHECK(!polylines[0].has("stroke-dasharray"));
    CHECK(polylines[1].attribute("stroke-dasharray") == "9 4");
    CHECK(polylines[2].attribute("stroke-dasharray") == "2 3");
    std::set<std::string> colours;
    for (const auto& p : polylines) colours.insert(p.attribute("stroke"));
    CHECK(colours.size() == 3);
    // The legend repeats each dash pattern on its sample line.
    std::size_t legend_dashes = 0;
    for (const auto& line : find_elements(svg, "line")) legend_dashes += line.attribute("stroke-dasharray") == "9 4";
    CHECK(legend_dashes == 1);
    // Series 1 carries circles, series 2 triangles: along the line every 90 px, and one in the legend.
    const std::size_t circles = count_elements(svg, "circle");
    CHECK(circles >= 5);
    CHECK(circles <= 12);
    std::size_t triangles = 0;
    for (const auto& p : find_elements(svg, "polygon")) triangles += point_count(p) == 3;
    CHECK(triangles >= 5);
    CHECK(triangles <= 12);
}

TEST_CASE("series styles differ in dash, symbol and colour") {
    std::set<std::tuple<std::string, int, std::string>> looks;
    for (std::size_t k = 0; k < 5; ++k) {
        Series s;
        apply_series_style(s, k);
        looks.insert({s.dash, static_cast<int>(s.symbol), s.colour});
        if (k > 0) CHECK(!s.dash.empty());
    }
    CHECK(looks.size() == 5);
}

TEST_CASE("titles wrap at spaces, preferring a semicolon, and keep every word") {
    const std::string title =
        "growth per unit time, plant.conf, T = 0.001; crossed: above 0.95, not accepted; 2 inconclusive";
    const auto lines = title_lines(title, 420.0);
    REQUIRE(lines.size() >= 2);
    std::string joined;
    for (const auto& line : lines) {
        CHECK(text_width_px(line, title_size_px) <= 420.0);
        joined += (joined.empty() ? "" : " ") + line;
    }
    CHECK(joined == title);
    CHECK(lines[0].back() == ';');
    CHECK(title_lines("short", 420.0).size() == 1);
    CHECK(title_lines("", 420.0).empty());
    CHECK(text_width_px("t \u2264 1", 10.0) == doctest::Approx(30.0));  // characters, not bytes
}

TEST_CASE("colour map layout: a long title wraps above the area, the colour-bar label stands right of its ticks") {
    ColourMapChart chart;
    chart.palette = Palette::sequential;
    chart.symmetric_range = false;
    chart.title =
        "growth per unit time, a_long_configuration_name.conf, T = 0.001; crossed: above 0.95, not accepted; "
        "3 inconclusive (sweep.csv); linear loop (saturation not applied)";
    chart.horizontal_label = "D1 offset (plant - design) [s]";
    chart.vertical_label = "D2 offset (plant - design) [s]";
    chart.value_label = "growth factor per s [-]";
    chart.field.horizontal = {-0.2, 0.0, 0.2};
    chart.field.vertical = {-0.1, 0.1};
    chart.field.values = {0.5, 0.9, 0.7, 1.2, 1.0, 0.3};
    const std::string svg = render_colour_map(chart);
    CHECK(xml_problem(svg).empty());
    std::vector<XmlElement> title;
    for (const auto& t : find_elements(svg, "text")) {
        if (t.attribute("font-weight") == "bold") title.push_back(t);
    }
    REQUIRE(title.size() >= 2);
    // The frame of the plot area is the first unfilled rectangle.
    double area_top = -1.0;
    for (const auto& r : find_elements(svg, "rect")) {
        if (r.attribute("fill") == "none") {
            area_top = number_attribute(r, "y");
            break;
        }
    }
    REQUIRE(area_top > 0.0);
    for (const auto& line : title) {
        CHECK(number_attribute(line, "y") < area_top - 10.0);
        CHECK(text_width_px(line.text, title_size_px) <= chart.width_px);
    }
    const auto bar_label = elements_with_text(svg, "text", "growth factor per s [-]");
    REQUIRE(bar_label.size() == 1);
    CHECK(bar_label[0].attribute("transform").rfind("rotate(-90 ", 0) == 0);
    const double label_x = number_attribute(bar_label[0], "x");
    const double label_y = number_attribute(bar_label[0], "y");
    CHECK(label_y > area_top);  // beside the bar, not above it where the title is
    for (const char* tick : {"0.4", "0.6", "0.8", "1"}) {
        const auto ticks = elements_with_text(svg, "text", tick);
        REQUIRE(!ticks.empty());
        for (const auto& t : ticks) CHECK(number_attribute(t, "x") + text_width_px(tick, 11.0) < label_x - 8.0);
    }
}

TEST_CASE("colour map on a signed log scale: decade ticks on the bar, early small values coloured") {
    ColourMapChart chart;
    chart.value_label = "u [-]";
    chart.field = travelling_wave(121, 21, 60.0);  // grows by e^12, about 1.6e5
    chart.mapping = ValueMapping::signed_log;
    chart.linear_below = 0.05;
    const std::string svg = render_colour_map(chart);
    CHECK(xml_problem(svg).empty());
    std::set<std::string> decade_labels;
    for (const auto& t : find_elements(svg, "text")) {
        if (t.text.rfind("10", 0) == 0 || t.text.rfind("-10", 0) == 0) decade_labels.insert(t.text);
    }
    CHECK(decade_labels.count("105") == 1);  // 10^5: base and superscript
    CHECK(decade_labels.count("-105") == 1);
    CHECK(decade_labels.size() >= 4);
    // The first time column (|u| <= 1) is not all the middle colour.
    const ColourScale scale{chart.palette, colour_map_value_range(chart), chart.levels, chart.mapping,
                            chart.linear_below};
    const std::string middle = scale.colour(0.0);
    CHECK(scale.colour(1.0) != middle);
    CHECK(scale.colour(-1.0) != middle);
}

TEST_CASE("surface of a kernel on a triangle: diagonal cells become triangles, cells outside are not drawn") {
    SurfaceChart chart;
    const std::size_t n = 11;
    for (std::size_t i = 0; i < n; ++i) {
        chart.field.horizontal.push_back(static_cast<double>(i) / (n - 1));
        chart.field.vertical.push_back(static_cast<double>(i) / (n - 1));
    }
    for (std::size_t h = 0; h < n; ++h) {
        for (std::size_t v = 0; v < n; ++v)
            chart.field.values.push_back(v >= h ? -1.0 - chart.field.horizontal[h] * chart.field.vertical[v] : NAN);
    }
    chart.title = "K(x,y)";
    chart.horizontal_label = "x [-]";
    chart.vertical_label = "y [-]";
    chart.value_label = "K [-]";
    const std::string svg = render_surface(chart);
    CHECK(xml_problem(svg).empty());
    std::size_t triangles = 0, quads = 0;
    for (const auto& p : find_elements(svg, "polygon")) {
        triangles += point_count(p) == 3;
        quads += point_count(p) == 4;
    }
    CHECK(triangles == n - 1);
    CHECK(quads == (n - 1) * (n - 2) / 2 + 3);  // plus floor and two walls
    for (const char* label : {"x [-]", "y [-]"}) CHECK(elements_with_text(svg, "text", label).size() == 1);
    CHECK(elements_with_text(svg, "text", "K [-]").size() == 2);  // the z axis and the colour bar
}

TEST_CASE("line chart: a wide legend goes below the area, a narrow one beside it") {
    LineChart chart;
    chart.x_label = "t [s]";
    for (const std::string label : {"case (i), state feedback with 101 sensors", "case (i), the outlet sensor only"}) {
        Series s;
        s.label = label;
        s.x = {0.0, 1.0, 2.0};
        s.y = {1.0, 2.0, 3.0};
        chart.series.push_back(s);
    }
    const auto below = [](const LineChart& c) {
        const std::string svg = render_line_chart(c);
        REQUIRE(xml_problem(svg).empty());
        const double axis_label_y = number_attribute(elements_with_text(svg, "text", "t [s]").at(0), "y");
        const double legend_y = number_attribute(elements_with_text(svg, "text", c.series[0].label).at(0), "y");
        return legend_y > axis_label_y;
    };
    CHECK(below(chart));
    // The plot area keeps the chart's width but for the margins.
    const std::string svg = render_line_chart(chart);
    const auto frame = find_elements(svg, "rect");
    CHECK(std::any_of(frame.begin(), frame.end(), [](const XmlElement& r) {
        return r.has("width") && number_attribute(r, "width") > 0.85 * 820.0;
    }));
    chart.series[0].label = "a";
    chart.series[1].label = "b";
    CHECK_FALSE(below(chart));
}

TEST_CASE("line chart: values under a log axis' floor run along it, and the floor is marked") {
    LineChart chart;
    chart.y_scale = Scale::log10;
    chart.max_log_decades = 4.0;
    Series s;
    for (int i = 0; i <= 100; ++i) {
        s.x.push_back(0.1 * i);
        s.y.push_back(i < 50 ? std::pow(10.0, -0.2 * i) : 0.0);  // 1 down to 1e-9.8, then exact zeros
    }
    chart.series.push_back(s);
    const std::string svg = render_line_chart(chart);
    CHECK(xml_problem(svg).empty());
    const auto floor_labels = find_elements(svg, "text");
    const auto floor = std::find_if(floor_labels.begin(), floor_labels.end(),
                                    [](const XmlElement& t) { return t.text.find("floor ") == 0; });
    REQUIRE(floor != floor_labels.end());
    CHECK(std::stod(floor->text.substr(6)) == doctest::Approx(1e-4));  // 4 decades below the top, 1
    std::size_t dotted = 0;
    for (const auto& line : find_elements(svg, "line")) dotted += line.attribute("stroke-dasharray") == "1 3";
    CHECK(dotted == 1);
    // Without values below the range there is no floor mark.
    chart.series[0].y.assign(chart.series[0].x.size(), 0.5);
    CHECK(render_line_chart(chart).find("floor") == std::string::npos);
}

TEST_CASE("colour map and surface: one-signed values get a one-signed range and the sequential palette") {
    ColourMapChart chart;
    label_field_chart(chart);
    chart.field.horizontal = {0.0, 1.0, 2.0};
    chart.field.vertical = {0.0, 1.0};
    chart.field.values = {0.5, 2.0, 1.0, 3.0, 0.25, 4.0};
    CHECK(colour_map_value_range(chart).lo == 0.0);
    CHECK(colour_map_value_range(chart).hi == 4.0);
    CHECK(colour_map_palette(chart) == Palette::sequential);
    for (double& v : chart.field.values) v = -v;
    CHECK(colour_map_value_range(chart).lo == -4.0);
    CHECK(colour_map_value_range(chart).hi == 0.0);
    chart.field.values[0] = 1.0;  // both signs: symmetric and diverging
    CHECK(colour_map_value_range(chart).lo == -4.0);
    CHECK(colour_map_value_range(chart).hi == 4.0);
    CHECK(colour_map_palette(chart) == Palette::diverging);
}

TEST_CASE("colour map: inconclusive cells are ringed and their value carries '?'") {
    ColourMapChart chart = sweep_style_chart();
    chart.inconclusive = {false, false, false, true, false, true};
    const std::string svg = render_colour_map(chart);
    CHECK(xml_problem(svg).empty());
    CHECK(count_elements(svg, "circle") == 2);
    CHECK(svg.find(">1.2?<") != std::string::npos);
    CHECK(svg.find(">0.3?<") != std::string::npos);
    CHECK(svg.find(">0.5<") != std::string::npos);
}
