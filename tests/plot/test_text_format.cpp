#include <doctest/doctest.h>

#include <cmath>

#include "pide/plot/text_format.hpp"

using pide::plot::compact_number;
using pide::plot::coordinate;
using pide::plot::escape_xml;

TEST_CASE("compact_number drops trailing zeros and shortens exponents") {
    CHECK(compact_number(0.0) == "0");
    CHECK(compact_number(-0.0) == "0");
    CHECK(compact_number(1.0) == "1");
    CHECK(compact_number(0.25) == "0.25");
    CHECK(compact_number(12.0) == "12");
    CHECK(compact_number(1e-5) == "1e-5");
    CHECK(compact_number(2.5e6) == "2.5e6");
    CHECK(compact_number(-3.2e-12) == "-3.2e-12");
    CHECK(compact_number(1.7e105) == "1.7e105");
    CHECK(compact_number(3.14159265, 4) == "3.142");
    CHECK(compact_number(3.14159265, 2) == "3.1");
    CHECK(compact_number(NAN) == "nan");
    CHECK(compact_number(-INFINITY) == "-inf");
}

TEST_CASE("compact_number round trips to the requested precision") {
    for (const double v : {1.234567e-7, 98765.4321, -0.000123456, 6.02e23}) {
        const double back = std::stod(compact_number(v, 6));
        CHECK(std::fabs(back - v) <= 5e-6 * std::fabs(v));
    }
}

TEST_CASE("coordinate rounds to a tenth of a pixel") {
    CHECK(coordinate(12.0) == "12");
    CHECK(coordinate(12.5) == "12.5");
    CHECK(coordinate(12.04) == "12");
    CHECK(coordinate(12.06) == "12.1");
    CHECK(coordinate(-3.14) == "-3.1");
    CHECK(coordinate(-0.01) == "0");
    CHECK(coordinate(799.96) == "800");
}

TEST_CASE("escape_xml replaces the five special characters") {
    CHECK(escape_xml("a<b & c>d") == "a&lt;b &amp; c&gt;d");
    CHECK(escape_xml("\"q\" 'a'") == "&quot;q&quot; &apos;a&apos;");
    CHECK(escape_xml("||u(t)||, t_F = 4") == "||u(t)||, t_F = 4");
    CHECK(escape_xml("") == "");
}
