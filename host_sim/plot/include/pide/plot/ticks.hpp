// pide/plot/ticks.hpp - tick positions for linear and log10 axes.
//
// Linear: step = m * 10^k with m in {1, 2, 2.5, 5, 10} is the smallest such
// step giving at most `max_ticks` ticks; ticks are the multiples of step in
// [lo, hi] (values within 1e-9 step of zero are exactly 0).
// nice_linear_range(lo, hi, n) widens [lo, hi] outwards to multiples of the
// step chosen for n ticks; an empty range (lo == hi) is widened around lo.
// Log10: ticks are the decades 10^k in [lo, hi], every `stride` decades with
// the stride the smallest of 1, 2, 3, 5, 10, 20, ... keeping at most
// `max_ticks`; nice_log_range widens to whole decades.
#pragma once

#include <cstddef>
#include <vector>

namespace pide::plot {

struct Range {
    double lo = 0.0;
    double hi = 1.0;
};

double nice_step(double lo, double hi, std::size_t max_ticks);
std::vector<double> linear_ticks(double lo, double hi, std::size_t max_ticks = 8);
Range nice_linear_range(double lo, double hi, std::size_t max_ticks = 8);

std::vector<double> log_ticks(double lo, double hi, std::size_t max_ticks = 9);
Range nice_log_range(double lo, double hi);

}  // namespace pide::plot
