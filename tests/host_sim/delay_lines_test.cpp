// The zero-order-hold input record and the interpolated outlet delay line.
#include "pide/sim/input_line.hpp"
#include "pide/sim/outlet_line.hpp"

#include <doctest/doctest.h>

#include <cmath>

using pide::sim::InputLine;
using pide::sim::OutletLine;

TEST_CASE("sim: input line holds each value over its period and reads the history before t = 0") {
    InputLine line(0.1, [](double tau) { return 10.0 + tau; });
    for (int k = 0; k < 5; ++k) line.push(static_cast<double>(k));
    const double d1 = 0.537;  // not a multiple of the period
    CHECK(line.value_at(0.3 - d1) == doctest::Approx(10.0 + 0.3 - d1));
    CHECK(line.value_at(0.8 - d1) == 2.0);   // 0.263 in [0.2, 0.3)
    CHECK(line.value_at(0.2) == 2.0);        // right-continuous at the switching instant
    CHECK(line.value_at(0.2 - 1e-6) == 1.0);
    CHECK(line.value_at(0.4999) == 4.0);
    CHECK_THROWS(line.value_at(0.5));        // U_5 is not held yet
    CHECK(line.energy_over_window(0.2) == doctest::Approx(0.1 * (16.0 + 9.0)));
}

TEST_CASE("sim: outlet line interpolates linearly between plant steps and keeps D2 of samples") {
    const double h = 0.01, d2 = 0.05;
    OutletLine line(h, d2, [](double tau) { return -1.0 + tau; });
    const auto signal = [](double t) { return 3.0 * t + 1.0; };  // linear: interpolation is exact
    for (int n = 0; n <= 100; ++n) line.push(signal(n * h));
    const double t = 100 * h;
    CHECK(line.value_at(t - 0.0537) == doctest::Approx(signal(t - 0.0537)).epsilon(1e-12));
    CHECK(line.value_at(t) == doctest::Approx(signal(t)));
    CHECK_THROWS(line.value_at(t - 0.2));  // older than the window
    OutletLine fresh(h, d2, [](double tau) { return -1.0 + tau; });
    fresh.push(1.0);
    CHECK(fresh.value_at(-0.02) == doctest::Approx(-1.02));
    fresh.scale(2.0);
    CHECK(fresh.value_at(-0.02) == doctest::Approx(-2.04));
    CHECK(fresh.value_at(0.0) == 2.0);
}
