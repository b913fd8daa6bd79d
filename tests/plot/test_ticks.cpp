#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "pide/plot/ticks.hpp"

using namespace pide::plot;

namespace {

bool is_nice_step(double step) {
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        if (std::fabs(mantissa - m) < 1e-9) return true;
    }
    return false;
}

}  // namespace

TEST_CASE("linear ticks for the paper's time axes") {
    CHECK(linear_ticks(0.0, 12.0, 8) == std::vector<double>{0, 2, 4, 6, 8, 10, 12});
    CHECK(linear_ticks(0.0, 30.0, 8) == std::vector<double>{0, 5, 10, 15, 20, 25, 30});
    const std::vector<double> unit = linear_ticks(0.0, 1.0, 6);
    REQUIRE(unit.size() == 6);
    for (std::size_t i = 0; i < unit.size(); ++i) CHECK(unit[i] == doctest::Approx(0.2 * static_cast<double>(i)));
}

TEST_CASE("linear ticks are nice, inside the range, evenly spaced and not too many") {
    const double ranges[][2] = {{0.0, 1.0},    {-3.7, 41.2}, {0.013, 0.0171}, {-1e6, 2.5e6},
                                {12.3, 12.31}, {-5.0, -1.0}, {0.0, 1e-9},     {3.0, 3.0}};
    for (const auto& r : ranges) {
        for (const std::size_t max_ticks : {3u, 5u, 8u, 12u}) {
            const std::vector<double> t = linear_ticks(r[0], r[1], max_ticks);
            CAPTURE(r[0]);
            CAPTURE(r[1]);
            CAPTURE(max_ticks);
            REQUIRE(t.size() >= 1);
            CHECK(t.size() <= max_ticks);
            if (t.size() < 2) continue;
            const double step = t[1] - t[0];
            CHECK(is_nice_step(step));
            for (std::size_t i = 1; i < t.size(); ++i) CHECK(t[i] - t[i - 1] == doctest::Approx(step));
            if (r[1] > r[0]) {
                CHECK(t.front() >= r[0] - 1e-9 * step);
                CHECK(t.back() <= r[1] + 1e-9 * step);
                CHECK(t.size() >= 2);
            }
        }
    }
}

TEST_CASE("a tick at zero is exactly zero") {
    for (const double v : linear_ticks(-0.3, 0.7, 11)) {
        if (std::fabs(v) < 1e-6) CHECK(v == 0.0);
    }
}

TEST_CASE("nice linear range widens outwards to tick multiples") {
    const Range r = nice_linear_range(0.13, 0.87, 9);  // 0.1 .. 0.9 is 9 ticks of 0.1
    CHECK(r.lo == doctest::Approx(0.1));
    CHECK(r.hi == doctest::Approx(0.9));
    const Range coarser = nice_linear_range(0.13, 0.87, 8);  // needs step 0.2
    CHECK(coarser.lo == doctest::Approx(0.0));
    CHECK(coarser.hi == doctest::Approx(1.0));
    const Range s = nice_linear_range(-41.0, 33.0, 8);
    CHECK(s.lo <= -41.0);
    CHECK(s.hi >= 33.0);
    CHECK(s.lo == doctest::Approx(-60.0));  // step 10 would need 10 ticks, 20 needs 6
    CHECK(s.hi == doctest::Approx(40.0));
    const Range flat = nice_linear_range(2.0, 2.0);
    CHECK(flat.lo < 2.0);
    CHECK(flat.hi > 2.0);
}

TEST_CASE("log ticks are decades with a stride when there are many") {
    CHECK(log_ticks(1e-3, 1e2, 9) == std::vector<double>{1e-3, 1e-2, 1e-1, 1, 1e1, 1e2});
    const std::vector<double> wide = log_ticks(1e-12, 1e2, 9);
    REQUIRE(wide.size() == 8);
    CHECK(wide.front() == doctest::Approx(1e-12));
    CHECK(wide.back() == doctest::Approx(1e2));
    for (std::size_t i = 1; i < wide.size(); ++i) CHECK(wide[i] / wide[i - 1] == doctest::Approx(100.0));
    const std::vector<double> huge = log_ticks(1e-30, 1e5, 9);
    CHECK(huge.size() <= 9);
    CHECK(huge.size() >= 4);
    const std::vector<double> inside = log_ticks(2.0, 900.0, 9);
    CHECK(inside == std::vector<double>{10.0, 100.0});
    CHECK_THROWS(log_ticks(0.0, 1.0));
}

TEST_CASE("nice log range is whole decades") {
    const Range r = nice_log_range(3.2e-7, 47.0);
    CHECK(r.lo == doctest::Approx(1e-7));
    CHECK(r.hi == doctest::Approx(1e2));
    const Range one = nice_log_range(10.0, 10.0);
    CHECK(one.hi / one.lo == doctest::Approx(10.0));
}
