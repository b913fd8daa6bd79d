#include "pide/plot/axis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pide::plot {

double Axis::to_pixel(double value) const {
    double fraction = 0.0;
    if (scale == Scale::log10) {
        const double a = std::log10(data.lo);
        const double b = std::log10(data.hi);
        fraction = (value > 0.0) ? (std::log10(value) - a) / (b - a) : 0.0;
    } else {
        fraction = (value - data.lo) / (data.hi - data.lo);
    }
    if (std::isnan(fraction)) fraction = 0.0;
    return pixel_lo + fraction * (pixel_hi - pixel_lo);
}

std::vector<double> Axis::ticks(std::size_t max_ticks) const {
    return scale == Scale::log10 ? log_ticks(data.lo, data.hi, max_ticks) : linear_ticks(data.lo, data.hi, max_ticks);
}

Range fit_range(const std::vector<double>& values, Scale scale, double max_decades) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    for (const double v : values) {
        if (!std::isfinite(v)) continue;
        if (scale == Scale::log10 && !(v > 0.0)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (scale == Scale::log10) {
        if (!(hi > 0.0)) return {1e-1, 1e1};
        lo = std::max(lo, hi * std::pow(10.0, -max_decades));
        return nice_log_range(lo, hi);
    }
    if (lo > hi) return {0.0, 1.0};
    return nice_linear_range(lo, hi);
}

}  // namespace pide::plot
