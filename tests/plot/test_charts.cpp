#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <numbers>
#include <string>
#include <vector>

#include "pide/plot/colour_map_chart.hpp"
#include "pide/plot/line_chart.hpp"
#include "pide/plot/surface_chart.hpp"
#include "xml_check.hpp"

using namespace pide::plot;
using pide::plot::test::count_elements;
using pide::plot::test::xml_problem;

namespace {

GridField travelling_wave(std::size_t nt, std::size_t nx, double t_end) {
    GridField f;
    for (std::size_t i = 0; i < nt; ++i) f.horizontal.push_back(t_end * static_cast<double>(i) / static_cast<double>(nt - 1));
    for (std::size_t j = 0; j < nx; ++j) f.vertical.push_back(static_cast<double>(j) / static_cast<double>(nx - 1));
    for (const double t : f.horizontal) {
        for (const double x : f.vertical) f.values.push_back(std::exp(0.2 * t) * std::sin(2.0 * std::numbers::pi * (x - t)));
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
    CHECK(rects > 241);             // every time column has at least one run
    CHECK(rects < 241 * 101 / 2);   // runs of equal colour were merged
    CHECK(svg.size() < 1500000);
}

TEST_CASE("sweep style colour map marks cells at or above a threshold") {
    ColourMapChart chart;
    chart.palette = Palette::sequential;
    chart.symmetric_range = false;
    chart.mark_at_or_above = 1.0;
    chart.annotate_values = true;
    chart.field.horizontal = {-0.2, 0.0, 0.2};
    chart.field.vertical = {-0.1, 0.1};
    chart.field.values = {0.5, 0.9, 0.7, 1.2, 1.0, 0.3};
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
