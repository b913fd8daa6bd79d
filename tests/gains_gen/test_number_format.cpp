// Printed numbers read back to the same bits, and are valid C++ literals of their type.
#include "pide/gains/number_format.hpp"

#include <doctest/doctest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace {

using pide::gains::double_literal;
using pide::gains::float_literal;

float read_float(std::string text) {
    REQUIRE(text.back() == 'f');
    text.pop_back();
    float value = 0.0f;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    REQUIRE(error == std::errc());
    REQUIRE(end == text.data() + text.size());
    return value;
}

double read_double(const std::string& text) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    REQUIRE(error == std::errc());
    REQUIRE(end == text.data() + text.size());
    return value;
}

bool is_literal_shape(const std::string& text) { return text.find_first_of(".e") != std::string::npos; }

}  // namespace

TEST_CASE("number format: literals keep their type") {
    CHECK(float_literal(1.0f) == "1.0f");
    CHECK(float_literal(-3.0f) == "-3.0f");
    CHECK(float_literal(0.1f) == "0.1f");
    CHECK(float_literal(16777216.0f) == "16777216.0f");
    CHECK(float_literal(-0.0f) == "-0.0f");
    CHECK(double_literal(2.0) == "2.0");
    CHECK(double_literal(0.001) == "0.001");
    CHECK(double_literal(1e-300) == "1e-300");
    CHECK_THROWS_AS(float_literal(std::numeric_limits<float>::infinity()), std::domain_error);
    CHECK_THROWS_AS(double_literal(std::nan("")), std::domain_error);
}

TEST_CASE("number format: extremes round-trip") {
    for (const float value : {std::numeric_limits<float>::max(), std::numeric_limits<float>::min(),
                              std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                              1e-30f, 3.4e-39f, 0.3f, -2.7399244f}) {
        CAPTURE(value);
        const std::string text = float_literal(value);
        CHECK(is_literal_shape(text));
        CHECK(std::bit_cast<std::uint32_t>(read_float(text)) == std::bit_cast<std::uint32_t>(value));
    }
    for (const double value : {std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                               std::numeric_limits<double>::denorm_min(), 0.1, 1.0 / 3.0, -1.2246467991473532e-16}) {
        CAPTURE(value);
        const std::string text = double_literal(value);
        CHECK(is_literal_shape(text));
        CHECK(std::bit_cast<std::uint64_t>(read_double(text)) == std::bit_cast<std::uint64_t>(value));
    }
}

TEST_CASE("number format: random bit patterns round-trip") {
    std::mt19937_64 random(20261213);
    int checked = 0;
    while (checked < 20000) {
        const std::uint64_t bits = random();
        const auto single = std::bit_cast<float>(static_cast<std::uint32_t>(bits));
        const auto wide = std::bit_cast<double>(bits);
        if (!std::isfinite(single) || !std::isfinite(wide)) continue;
        const std::string f = float_literal(single), d = double_literal(wide);
        if (std::bit_cast<std::uint32_t>(read_float(f)) != std::bit_cast<std::uint32_t>(single) || !is_literal_shape(f))
            FAIL("float " << f);
        if (std::bit_cast<std::uint64_t>(read_double(d)) != std::bit_cast<std::uint64_t>(wide) || !is_literal_shape(d))
            FAIL("double " << d);
        ++checked;
    }
    CHECK(checked == 20000);
}
