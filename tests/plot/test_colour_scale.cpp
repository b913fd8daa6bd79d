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
