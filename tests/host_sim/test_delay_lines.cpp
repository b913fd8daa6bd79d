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
    CHECK(line.value_at(0.8 - d1) == 2.0);  // 0.263 in [0.2, 0.3)
    CHECK(line.value_at(0.2) == 2.0);       // right-continuous at the switching instant
    CHECK(line.value_at(0.2 - 1e-6) == 1.0);
    CHECK(line.value_at(0.4999) == 4.0);
    CHECK(line.value_at(0.5) == 4.0);   // the step to U_5 (not held yet) reads the older side
    CHECK_THROWS(line.value_at(0.55));  // U_5 is not held yet
    CHECK(line.energy_over_window(0.2) == doctest::Approx(0.1 * (16.0 + 9.0)));
}

TEST_CASE("sim: input line reports the steps of the hold, and its energy reaches into the history") {
    InputLine line(0.1, [](double tau) { return 10.0 + tau; });
    for (int k = 0; k < 3; ++k) line.push(static_cast<double>(2 * k));
    const auto at_two = line.step_between(0.15, 0.2);  // the step to U_2 at t = 0.2 counts at the end
    REQUIRE(at_two);
    CHECK(at_two->jump == 2.0);
    CHECK(at_two->time_s == doctest::Approx(0.2));
    CHECK_FALSE(line.step_between(0.2, 0.25));  // ... and not at the start
    CHECK_FALSE(line.step_between(0.21, 0.29));
    const auto first = line.step_between(-0.05, 0.0);  // from the history's end, 10, to U_0 = 0
    REQUIRE(first);
    CHECK(first->jump == -10.0);
    CHECK_FALSE(line.step_between(0.25, 0.3 + 0.01));  // the step to U_3: not held yet, no jump
    InputLine fresh(0.1, [](double tau) { return 10.0 + tau; });
    fresh.push(1.0);
    // U_0 and the history at -0.1, -0.2: the window [t - 0.3, t] before any other push.
    const double expected = 0.1 * (1.0 + 9.9 * 9.9 + 9.8 * 9.8);
    CHECK(fresh.energy_over_window(0.3) == doctest::Approx(expected));
}

TEST_CASE("sim: a step of the hold on a plant node enters the inlet at age 0, whatever the rounding of the time") {
    // T = 0.0025 on the grid 1/1600 and D1 = 1.5: every step of the hold is on a node, but
    // (n + 1) h - D1 is rounded; a jump left 1e-13 of a step off its node stays off the outlet
    // node, and the plant then reads its delayed outlet across it as a ramp.
    const double period = 0.0025, h = 1.0 / 1600.0, d1 = 1.5;
    InputLine line(period, [](double) { return 0.0; });
    for (int k = 0; k < 800; ++k) line.push(static_cast<double>(k % 7) - 3.0);
    int jumps = 0;
    for (int n = 0; n < 3100; ++n) {
        const double to = static_cast<double>(n + 1) * h - d1;
        const pide::sim::InletStep in = line.inlet_step(to, h);
        CHECK(in.value == line.value_at(to));
        if (in.jump == 0.0) continue;
        ++jumps;
        CHECK_MESSAGE(in.age == 0.0, "plant step " << n << ": age " << in.age);
    }
    CHECK(jumps == 176);  // the steps k T in (-h - D1, 3100 h - D1] = (.., 0.4375]: k = 0..175
    const pide::sim::InletStep off = line.inlet_step(0.3 + 0.4 * h, h);  // off the node: its age
    CHECK(off.jump == 1.0);
    CHECK(off.age == doctest::Approx(0.4));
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
    // One sample so far: the window [-D2, 0] is the history at -h, ..., -5h.
    double history_energy = 1.0;
    for (int m = 1; m <= 5; ++m) history_energy += (-1.0 - m * h) * (-1.0 - m * h);
    CHECK(fresh.energy_over_window() == doctest::Approx(h * history_energy));
    fresh.scale(2.0);
    CHECK(fresh.value_at(-0.02) == doctest::Approx(-2.04));
    CHECK(fresh.value_at(0.0) == 2.0);
    CHECK(fresh.energy_over_window() == doctest::Approx(4.0 * h * history_energy));
}
