#include <doctest/doctest.h>

#include <set>
#include <string>

#include "pide/plot/colour_scale.hpp"

using namespace pide::plot;

TEST_CASE("hex colours") {
    CHECK(to_hex({0, 0, 0}) == "#000000");
    CHECK(to_hex({255, 16, 1}) == "#ff1001");
}

TEST_CASE("diverging palette is dark at the ends and light in the middle") {
    const auto light = [](Rgb c) { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b; };
    const Rgb blue = palette_colour(Palette::diverging, 0.0);
    const Rgb middle = palette_colour(Palette::diverging, 0.5);
    const Rgb red = palette_colour(Palette::diverging, 1.0);
    CHECK(blue.b > blue.r);
    CHECK(red.r > red.b);
    CHECK(light(middle) > 230.0);
    CHECK(light(blue) < 100.0);
    CHECK(light(red) < 100.0);
    CHECK(to_hex(palette_colour(Palette::diverging, -3.0)) == to_hex(blue));
    CHECK(to_hex(palette_colour(Palette::diverging, 7.0)) == to_hex(red));
}

TEST_CASE("sequential palette brightens monotonically") {
    double previous = -1.0;
    for (int k = 0; k <= 20; ++k) {
        const Rgb c = palette_colour(Palette::sequential, k / 20.0);
        const double l = 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
        CHECK(l > previous);
        previous = l;
    }
}

TEST_CASE("scale fraction clamps and quantises to band centres") {
    const ColourScale s{Palette::diverging, {-2.0, 2.0}, 0};
    CHECK(s.fraction(-2.0) == doctest::Approx(0.0));
    CHECK(s.fraction(0.0) == doctest::Approx(0.5));
    CHECK(s.fraction(1.0) == doctest::Approx(0.75));
    CHECK(s.fraction(9.0) == doctest::Approx(1.0));
    const ColourScale q{Palette::diverging, {0.0, 1.0}, 4};
    CHECK(q.fraction(0.0) == doctest::Approx(0.125));
    CHECK(q.fraction(0.3) == doctest::Approx(0.375));
    CHECK(q.fraction(1.0) == doctest::Approx(0.875));
    std::set<std::string> distinct;
    for (int k = 0; k <= 1000; ++k) distinct.insert(q.colour(k / 1000.0));
    CHECK(distinct.size() == 4);
}

TEST_CASE("signed log scale: symmetric, one share of the colours per decade, invertible") {
    const ColourScale s{Palette::diverging, {-1e5, 1e5}, 0, ValueMapping::signed_log, 0.1};
    CHECK(s.position(0.0) == doctest::Approx(0.5));
    CHECK(s.position(-1e5) == doctest::Approx(0.0));
    CHECK(s.position(1e5) == doctest::Approx(1.0));
    for (const double v : {0.01, 0.7, 30.0, 4e4}) {
        CAPTURE(v);
        CHECK(s.position(-v) == doctest::Approx(1.0 - s.position(v)));
        CHECK(s.value_at(s.position(v)) == doctest::Approx(v).epsilon(1e-12));
        CHECK(s.value_at(s.position(-v)) == doctest::Approx(-v).epsilon(1e-12));
    }
    // Far above c every decade takes the same step.
    const double step = s.position(1e3) - s.position(1e2);
    CHECK(s.position(1e4) - s.position(1e3) == doctest::Approx(step).epsilon(1e-3));
    CHECK(step > 0.05);
    // A value of 1 next to 1e5 is clearly coloured (a linear scale leaves it at the white middle).
    const ColourScale linear{Palette::diverging, {-1e5, 1e5}, 49};
    ColourScale logarithmic = s;
    logarithmic.levels = 49;
    CHECK(linear.colour(1.0) == linear.colour(0.0));
    CHECK(logarithmic.colour(1.0) != logarithmic.colour(0.0));
    CHECK(logarithmic.fraction(7e5) == doctest::Approx(1.0 - 0.5 / 49));
}
