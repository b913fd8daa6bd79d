#include "pide/plot/colour_scale.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace pide::plot {

namespace {

using Anchors = std::array<std::array<double, 3>, 5>;

constexpr Anchors diverging_anchors{{{30, 60, 140}, {100, 150, 210}, {246, 246, 246}, {230, 120, 80}, {150, 20, 40}}};
constexpr Anchors sequential_anchors{{{45, 20, 85}, {45, 90, 155}, {35, 160, 140}, {140, 205, 75}, {250, 230, 60}}};

}  // namespace

Rgb palette_colour(Palette palette, double fraction) {
    const Anchors& anchors = palette == Palette::diverging ? diverging_anchors : sequential_anchors;
    const double f = std::isnan(fraction) ? 0.5 : std::clamp(fraction, 0.0, 1.0);
    const double position = f * 4.0;
    const auto segment = std::min<std::size_t>(3, static_cast<std::size_t>(position));
    const double w = position - static_cast<double>(segment);
    const auto mix = [&](std::size_t channel) {
        const double v = (1.0 - w) * anchors[segment][channel] + w * anchors[segment + 1][channel];
        return static_cast<std::uint8_t>(std::lround(v));
    };
    return {mix(0), mix(1), mix(2)};
}

std::string to_hex(Rgb colour) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", colour.r, colour.g, colour.b);
    return buffer;
}

namespace {

double signed_log(double value, double c) { return std::copysign(std::log10(1.0 + std::fabs(value) / c), value); }

double signed_exp(double s, double c) { return std::copysign(c * (std::pow(10.0, std::fabs(s)) - 1.0), s); }

}  // namespace

double ColourScale::position(double value) const {
    if (mapping == ValueMapping::signed_log && linear_below > 0.0) {
        const double a = signed_log(values.lo, linear_below);
        const double b = signed_log(values.hi, linear_below);
        return b > a ? (signed_log(value, linear_below) - a) / (b - a) : 0.5;
    }
    const double span = values.hi - values.lo;
    return span > 0.0 ? (value - values.lo) / span : 0.5;
}

double ColourScale::value_at(double p) const {
    if (mapping == ValueMapping::signed_log && linear_below > 0.0) {
        const double a = signed_log(values.lo, linear_below);
        const double b = signed_log(values.hi, linear_below);
        return signed_exp(a + p * (b - a), linear_below);
    }
    return values.lo + p * (values.hi - values.lo);
}

double ColourScale::fraction(double value) const {
    double f = position(value);
    if (std::isnan(f)) f = 0.5;
    f = std::clamp(f, 0.0, 1.0);
    if (levels > 0) {
        const double band = std::min(std::floor(f * levels), static_cast<double>(levels - 1));
        f = (band + 0.5) / levels;
    }
    return f;
}

std::string ColourScale::colour(double value) const { return to_hex(palette_colour(palette, fraction(value))); }

}  // namespace pide::plot
