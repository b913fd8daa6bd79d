#include "pide/gains/number_format.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pide::gains {

namespace {

template <typename Real>
std::string shortest(Real value) {
    std::array<char, 64> buffer{};
    const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (error != std::errc()) throw std::runtime_error("number formatting failed");
    return std::string(buffer.data(), end);
}

template <typename Real>
std::string literal(Real value, const char* suffix) {
    if (!std::isfinite(value)) throw std::domain_error("a non-finite value has no C++ literal");
    std::string text = shortest(value);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text + suffix;
}

}  // namespace

std::string shortest_decimal(double value) { return shortest(value); }
std::string shortest_decimal(float value) { return shortest(value); }
std::string double_literal(double value) { return literal(value, ""); }
std::string float_literal(float value) { return literal(value, "f"); }

std::string three_significant(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return buffer;
}

}  // namespace pide::gains
