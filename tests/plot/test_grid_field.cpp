#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "pide/plot/grid_field.hpp"

using namespace pide::plot;

namespace {

GridField ramp(std::size_t nh, std::size_t nv) {
    GridField f;
    for (std::size_t h = 0; h < nh; ++h) f.horizontal.push_back(0.1 * static_cast<double>(h));
    for (std::size_t v = 0; v < nv; ++v) f.vertical.push_back(static_cast<double>(v) / static_cast<double>(nv - 1));
    for (std::size_t h = 0; h < nh; ++h) {
        for (std::size_t v = 0; v < nv; ++v)
            f.values.push_back(1000.0 * static_cast<double>(h) + static_cast<double>(v));
    }
    return f;
}

}  // namespace

TEST_CASE("grid field indexing is horizontal-major") {
    const GridField f = ramp(5, 3);
    CHECK(f.at(0, 0) == 0.0);
    CHECK(f.at(0, 2) == 2.0);
    CHECK(f.at(4, 1) == 4001.0);
}

TEST_CASE("validate rejects mismatched sizes and unordered nodes") {
    GridField f = ramp(4, 4);
    CHECK_NOTHROW(f.validate());
    f.values.pop_back();
    CHECK_THROWS_AS(f.validate(), std::invalid_argument);
    GridField g = ramp(4, 4);
    g.vertical[2] = g.vertical[1];
    CHECK_THROWS_AS(g.validate(), std::invalid_argument);
}

TEST_CASE("thinning keeps the ends and respects the limits") {
    const GridField f = ramp(301, 101);
    const GridField t = f.thinned(90, 34);
    CHECK(t.horizontal.size() <= 90);
    CHECK(t.vertical.size() <= 34);
    CHECK(t.horizontal.size() >= 45);
    CHECK(t.vertical.size() >= 17);
    CHECK(t.horizontal.front() == f.horizontal.front());
    CHECK(t.horizontal.back() == f.horizontal.back());
    CHECK(t.vertical.back() == f.vertical.back());
    for (std::size_t h = 0; h < t.horizontal.size(); ++h) {
        for (std::size_t v = 0; v < t.vertical.size(); ++v) {
            const double expected = 1000.0 * std::round(t.horizontal[h] / 0.1) + std::round(t.vertical[v] * 100.0);
            CHECK(t.at(h, v) == doctest::Approx(expected));
        }
    }
    const GridField same = ramp(5, 3).thinned(90, 34);
    CHECK(same.values == ramp(5, 3).values);
}

TEST_CASE("cell edges sit half way between nodes") {
    const std::vector<double> e = cell_edges({0.0, 1.0, 3.0});
    REQUIRE(e.size() == 4);
    CHECK(e[0] == doctest::Approx(-0.5));
    CHECK(e[1] == doctest::Approx(0.5));
    CHECK(e[2] == doctest::Approx(2.0));
    CHECK(e[3] == doctest::Approx(4.0));
    CHECK(cell_edges({2.0}) == std::vector<double>{1.5, 2.5});
}
