#include <doctest/doctest.h>

#include <cmath>

#include "pide/plot/axis.hpp"

using namespace pide::plot;

TEST_CASE("linear axis maps the range ends to the pixel ends, also inverted") {
    const Axis x{{0.0, 12.0}, Scale::linear, 80.0, 680.0};
    CHECK(x.to_pixel(0.0) == doctest::Approx(80.0));
    CHECK(x.to_pixel(12.0) == doctest::Approx(680.0));
    CHECK(x.to_pixel(3.0) == doctest::Approx(230.0));
    const Axis y{{-2.0, 2.0}, Scale::linear, 400.0, 40.0};
    CHECK(y.to_pixel(-2.0) == doctest::Approx(400.0));
    CHECK(y.to_pixel(0.0) == doctest::Approx(220.0));
    CHECK(y.to_pixel(2.0) == doctest::Approx(40.0));
    CHECK(y.to_pixel(4.0) == doctest::Approx(-140.0));
}

TEST_CASE("log axis spaces decades equally and puts non-positive values at the bottom") {
    const Axis y{{1e-12, 1e4}, Scale::log10, 400.0, 80.0};
    const double per_decade = (400.0 - 80.0) / 16.0;
    for (int k = -12; k <= 4; ++k) {
        CHECK(y.to_pixel(std::pow(10.0, k)) == doctest::Approx(400.0 - per_decade * (k + 12)));
    }
    CHECK(y.to_pixel(std::sqrt(10.0)) == doctest::Approx(400.0 - per_decade * 12.5));
    CHECK(y.to_pixel(0.0) == doctest::Approx(400.0));
    CHECK(y.to_pixel(-5.0) == doctest::Approx(400.0));
    CHECK(y.to_pixel(NAN) == doctest::Approx(400.0));
}

TEST_CASE("fit_range covers the data with nice ends") {
    const Range lin = fit_range({0.3, -1.7, 2.2, NAN}, Scale::linear);
    CHECK(lin.lo <= -1.7);
    CHECK(lin.hi >= 2.2);
    CHECK(lin.lo > -3.0);
    CHECK(lin.hi < 3.5);
    const Range lg = fit_range({0.0, 3e-9, 0.5, 34.0}, Scale::log10);
    CHECK(lg.lo == doctest::Approx(1e-9));
    CHECK(lg.hi == doctest::Approx(1e2));
    const Range limited = fit_range({1e-300, 1.0}, Scale::log10, 6.0);
    CHECK(limited.lo == doctest::Approx(1e-6));
    const Range none = fit_range({0.0, -1.0}, Scale::log10);
    CHECK(none.lo > 0.0);
}
