#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pide/plot/decimate.hpp"

using namespace pide::plot;

TEST_CASE("decimation keeps at most four points per column and the envelope") {
    std::vector<Point> points;
    const std::size_t n = 120000;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = 600.0 * static_cast<double>(i) / static_cast<double>(n - 1);
        points.push_back({x, 200.0 + 150.0 * std::sin(0.37 * static_cast<double>(i))});
    }
    const std::vector<Point> thin = decimate_by_column(points, 1.0);
    CHECK(thin.size() <= 4 * 601);
    CHECK(thin.size() >= 2 * 600);
    CHECK(thin.front().x == points.front().x);
    CHECK(thin.back().x == points.back().x);
    for (std::size_t i = 1; i < thin.size(); ++i) CHECK(thin[i].x >= thin[i - 1].x);
    const auto by_y = [](const Point& a, const Point& b) { return a.y < b.y; };
    CHECK(std::min_element(thin.begin(), thin.end(), by_y)->y ==
          std::min_element(points.begin(), points.end(), by_y)->y);
    CHECK(std::max_element(thin.begin(), thin.end(), by_y)->y ==
          std::max_element(points.begin(), points.end(), by_y)->y);
    // Per column, the extremes survive.
    for (int column = 0; column < 600; column += 37) {
        double lo = INFINITY, hi = -INFINITY, thin_lo = INFINITY, thin_hi = -INFINITY;
        for (const Point& p : points) {
            if (std::floor(p.x) == column) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
        }
        for (const Point& p : thin) {
            if (std::floor(p.x) == column) thin_lo = std::min(thin_lo, p.y), thin_hi = std::max(thin_hi, p.y);
        }
        CHECK(thin_lo == lo);
        CHECK(thin_hi == hi);
    }
}

TEST_CASE("a sparse series passes unchanged and non-finite points are dropped") {
    const std::vector<Point> points{{0, 1}, {10, 5}, {20, NAN}, {30, 2}, {INFINITY, 3}};
    const std::vector<Point> thin = decimate_by_column(points, 1.0);
    REQUIRE(thin.size() == 3);
    CHECK(thin[0].x == 0.0);
    CHECK(thin[1].x == 10.0);
    CHECK(thin[2].x == 30.0);
}
