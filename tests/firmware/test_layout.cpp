// pide::layout::whole_periods (shared by the firmware's contract and the generator's
// outlet grid): the count n when value/T = n is whole, else 0, against cases whose
// answer is known in closed form: value = m T from the exact ratio m/k with T = 1/k,
// values half a period off, the tolerance edges, and what is never whole (below one
// period, periods <= 0, NaN, infinities, counts beyond kLargestWholePeriods).
#include <doctest/doctest.h>

#include <cstddef>
#include <limits>

#include "pide/layout.hpp"

using pide::layout::whole_periods;

static_assert(whole_periods(2.0, 0.5) == 4, "usable in constant expressions");
static_assert(whole_periods(0.75, 0.5) == 0, "usable in constant expressions");

TEST_CASE("layout: whole_periods counts m for value m/k and period 1/k") {
    for (std::size_t k = 1; k <= 400; k += 3) {
        const double period = 1.0 / static_cast<double>(k);
        for (std::size_t m = 1; m <= 3 * k; m += 1 + k / 7) {
            const double value = static_cast<double>(m) / static_cast<double>(k);
            CHECK(whole_periods(value, period) == m);
            CHECK(whole_periods(value + 0.5 * period, period) == 0);  // m + 1/2 periods
            CHECK(whole_periods(value - 0.25 * period, period) == 0);
        }
    }
}

TEST_CASE("layout: whole_periods on the decimal periods of the configurations") {
    CHECK(whole_periods(1.0, 0.001) == 1000);
    CHECK(whole_periods(2.0, 0.001) == 2000);
    CHECK(whole_periods(0.3, 0.1) == 3);  // 0.3/0.1 = 2.9999999999999996 in doubles
    CHECK(whole_periods(1.0, 0.01) == 100);
    CHECK(whole_periods(1.005, 0.01) == 0);  // D1/T = 100.5
    CHECK(whole_periods(1.0, 0.003) == 0);   // 1/T = 333.33...
}

TEST_CASE("layout: whole_periods within the relative tolerance and just beyond it") {
    const double tolerance = pide::layout::kWholeTolerance;
    CHECK(whole_periods(1000.0 * (1.0 + 0.1 * tolerance), 1.0) == 1000);
    CHECK(whole_periods(1000.0 * (1.0 - 0.1 * tolerance), 1.0) == 1000);
    CHECK(whole_periods(1000.0 * (1.0 + 10.0 * tolerance), 1.0) == 0);
    CHECK(whole_periods(1000.0 * (1.0 - 10.0 * tolerance), 1.0) == 0);
}

TEST_CASE("layout: whole_periods is 0 below one period, for bad periods and beyond the largest count") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(whole_periods(0.0, 0.1) == 0);
    CHECK(whole_periods(0.05, 0.1) == 0);
    CHECK(whole_periods(-0.2, 0.1) == 0);
    CHECK(whole_periods(1.0, 0.0) == 0);
    CHECK(whole_periods(1.0, -0.1) == 0);
    CHECK(whole_periods(nan, 0.1) == 0);
    CHECK(whole_periods(1.0, nan) == 0);
    CHECK(whole_periods(inf, 0.1) == 0);
    CHECK(whole_periods(1.0, inf) == 0);
    CHECK(whole_periods(pide::layout::kLargestWholePeriods, 1.0) == 100000000u);
    CHECK(whole_periods(pide::layout::kLargestWholePeriods - 1.0, 1.0) == 99999999u);
    CHECK(whole_periods(2.0 * pide::layout::kLargestWholePeriods, 1.0) == 0);
    CHECK(whole_periods(1.0, 1e-9) == 0);
}
