// pide/plot/colour_scale.hpp - value -> colour for colour maps and surfaces.
//
// A palette is piecewise linear in RGB between five anchors at fractions
// 0, 1/4, 1/2, 3/4, 1. diverging: dark blue - light blue - near white - orange
// red - dark red (for signed fields, 0 in the middle of a symmetric range);
// sequential: dark violet - blue - teal - green - yellow (for magnitudes).
// ColourScale::fraction(v) = clamp((v - lo)/(hi - lo), 0, 1); with levels > 0
// the fraction is snapped to the centre of one of `levels` equal bands, so
// neighbouring cells share colours and can be merged.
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

struct ColourScale {
    Palette palette = Palette::diverging;
    Range values;
    int levels = 0;  ///< 0: continuous

    double fraction(double value) const;
    std::string colour(double value) const;
};

}  // namespace pide::plot
