// "did you mean ...?" (pide/gains/nearest_name.hpp): the distance against hand-counted
// edits, the limit, and the suggestion text.
#include "pide/gains/nearest_name.hpp"

#include <doctest/doctest.h>

#include <array>
#include <string_view>

using pide::gains::did_you_mean;
using pide::gains::edit_distance;
using pide::gains::nearest_name;

TEST_CASE("edit distance: insertions, deletions, substitutions and swaps of neighbours, case ignored") {
    CHECK(edit_distance("period", "period") == 0);
    CHECK(edit_distance("peroid", "period") == 1);   // one swap
    CHECK(edit_distance("perod", "period") == 1);    // one insertion
    CHECK(edit_distance("periods", "period") == 1);  // one deletion
    CHECK(edit_distance("Period", "period") == 0);   // case
    CHECK(edit_distance("kitten", "sitting") == 3);  // k->s, e->i, +g
    CHECK(edit_distance("", "abc") == 3);
    CHECK(edit_distance("abc", "") == 3);
    CHECK(edit_distance("ab", "ba") == 1);
}

TEST_CASE("nearest name: the nearest known one within a third of the length, else none") {
    constexpr std::array<std::string_view, 5> keys{"c", "f", "D1", "D2", "period"};
    CHECK(nearest_name("peroid", keys) == std::string_view("period"));
    CHECK(nearest_name("d1", keys) == std::string_view("D1"));
    CHECK_FALSE(nearest_name("sensors", keys).has_value());
    CHECK_FALSE(nearest_name("pxyzod", keys).has_value());  // 3 edits from "period": more than 6 / 3
    CHECK(did_you_mean("perid", keys) == " (did you mean 'period'?)");
    CHECK(did_you_mean("quadrature", keys).empty());
}
