// pide/plot/colour_scale.hpp - value -> colour for colour maps and surfaces.
//
// A palette is piecewise linear in RGB between five anchors at fractions
// 0, 1/4, 1/2, 3/4, 1. diverging: dark blue - light blue - near white - orange
// red - dark red (for signed fields, 0 in the middle of a symmetric range);
// sequential: dark violet - blue - teal - green - yellow (for magnitudes).
//
// ColourScale::position(v) places a value on [0, 1]:
//   linear      p(v) = (v - lo) / (hi - lo)
//   signed_log  p(v) = (s(v) - s(lo)) / (s(hi) - s(lo)),  s(v) = sign(v) log10(1 + |v|/c)
// with c = linear_below: linear for |v| << c, every decade above c gets the
// same share of the colours (a field growing by 10^5 shows its early
// values too), and s(-v) = -s(v) keeps 0 in the middle of a symmetric range.
// fraction(v) = clamp(p(v), 0, 1); with levels > 0 it is snapped to the
// centre of one of `levels` equal bands, so neighbouring cells share colours
// and can be merged.
#pragma once

#include <cstdint>
#include <string>

#include "pide/plot/ticks.hpp"

namespace pide::plot {

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
};

enum class Palette { diverging, sequential };

Rgb palette_colour(Palette palette, double fraction);
std::string to_hex(Rgb colour);

enum class ValueMapping { linear, signed_log };

struct ColourScale {
    Palette palette = Palette::diverging;
    Range values;
    int levels = 0;  ///< 0: continuous
    ValueMapping mapping = ValueMapping::linear;
    double linear_below = 1.0;  ///< c of signed_log, > 0

    double position(double value) const;     ///< p(v), not clamped
    double value_at(double position) const;  ///< inverse of position()
    double fraction(double value) const;
    std::string colour(double value) const;
};

}  // namespace pide::plot
