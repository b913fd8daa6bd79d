// pide/plot/axis.hpp - mapping data values to pixels along one axis.
//
// Linear:  p(v) = p_lo + (v - lo) / (hi - lo) * (p_hi - p_lo)
// Log10:   p(v) = p_lo + (log10 v - log10 lo) / (log10 hi - log10 lo) * (p_hi - p_lo)
// p_hi < p_lo is allowed (screen y grows downwards). On a log axis values
// <= 0 (and NaN) map to the lower end, so zeros in a decaying norm do not
// break a plot. Values outside [lo, hi] extrapolate; drawing code clips.
#pragma once

#include <vector>

#include "pide/plot/ticks.hpp"

namespace pide::plot {

enum class Scale { linear, log10 };

struct Axis {
    Range data;
    Scale scale = Scale::linear;
    double pixel_lo = 0.0;  ///< pixel of data.lo
    double pixel_hi = 1.0;  ///< pixel of data.hi

    double to_pixel(double value) const;
    std::vector<double> ticks(std::size_t max_ticks = 8) const;
};

/// A range covering `values` (finite ones; positive ones on a log axis),
/// widened to nice tick multiples or whole decades. A log range is limited to
/// at most `max_decades` below its top so one exact zero cannot flatten a plot.
Range fit_range(const std::vector<double>& values, Scale scale, double max_decades = 16.0);

}  // namespace pide::plot
