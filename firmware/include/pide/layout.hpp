// pide/layout.hpp - where the gain tables are sampled (one definition, shared by
// gains_gen, the firmware and host_sim; C++17, constexpr, no libm).
//
// Delay histories. A delay D sampled at period T has lags
//
//     lag_m = m T,  m = 0 .. n,   n = floor(D/T)          (whole lags)
//     lag_{n+1} = D                                       (end node, only when D/T is not whole)
//
//     lag:  0    T    2T   ...   nT    D
//           |----|----|--- ... --|--|
//                                 ^ end fraction e = D/T - n, 0 < e < 1
//
// Spatial nodes. With M point sensors (spacing dy = 1/(M-1)) and a period
// T < dy, the transport reconstruction refines each sensor gap into R equal
// parts (R = ceil(dy/T)); node i sits at y_i = i/((M-1)R), i = 0..(M-1)R, and
// between sensors j and j+1 it is read from sensor j's short history at the
// time lag (i - jR) dy/R. R = 1 means point sensors only.
#pragma once

#include <cstddef>

namespace pide::layout {

/// Relative slack when deciding that a ratio of two decimal inputs is whole.
inline constexpr double kWholeTolerance = 1e-9;

struct DelayGrid {
    std::size_t whole_lags = 0;  ///< n: lags 0, T, ..., nT are inside [0, D]
    double end_fraction = 0.0;   ///< (D - nT)/T in [0, 1); 0 when D is a multiple of T
    std::size_t node_count = 0;  ///< table length: n + 1, plus 1 for the end node
};

constexpr DelayGrid delay_grid(double delay_s, double period_s) {
    const double ratio = delay_s / period_s;
    auto whole = static_cast<std::size_t>(ratio + kWholeTolerance * (1.0 + ratio));
    double fraction = ratio - static_cast<double>(whole);
    if (fraction < kWholeTolerance * (1.0 + ratio)) fraction = 0.0;
    DelayGrid grid;
    grid.whole_lags = whole;
    grid.end_fraction = fraction;
    grid.node_count = whole + 1 + (fraction > 0.0 ? 1 : 0);
    return grid;
}

/// Largest count whole_periods() reports: there the band kWholeTolerance (1 + n) is
/// 0.1 period; towards 5e8 it reaches half a period, and every ratio would pass as whole.
inline constexpr double kLargestWholePeriods = 1e8;

/// n when value_s / period_s is a whole number n >= 1 (within kWholeTolerance, as
/// delay_grid() decides it) and at most kLargestWholePeriods; 0 otherwise: not whole,
/// below one period, a period that is not > 0, or a NaN.
constexpr std::size_t whole_periods(double value_s, double period_s) {
    if (!(period_s > 0.0)) return 0;
    const double ratio = value_s / period_s;
    if (!(ratio > 0.0 && ratio <= kLargestWholePeriods)) return 0;
    const DelayGrid grid = delay_grid(value_s, period_s);
    return grid.end_fraction == 0.0 ? grid.whole_lags : 0;
}

/// Lag of table node m [s].
constexpr double lag_s(std::size_t m, const DelayGrid& grid, double period_s) {
    return m <= grid.whole_lags ? static_cast<double>(m) * period_s
                                : (static_cast<double>(grid.whole_lags) + grid.end_fraction) * period_s;
}

/// Fine nodes per sensor gap: 1 (point sensors) unless enabled and T < dy.
constexpr std::size_t reconstruction_factor(std::size_t sensor_count, double period_s, bool enabled) {
    if (!enabled || sensor_count < 2) return 1;
    const double ratio = 1.0 / (static_cast<double>(sensor_count - 1) * period_s);  // dy / T
    if (ratio <= 1.0 + kWholeTolerance) return 1;
    auto factor = static_cast<std::size_t>(ratio);
    if (ratio - static_cast<double>(factor) > kWholeTolerance * ratio) ++factor;
    return factor;
}

constexpr std::size_t spatial_node_count(std::size_t sensor_count, std::size_t factor) {
    return (sensor_count - 1) * factor + 1;
}

constexpr double spatial_node_position(std::size_t i, std::size_t sensor_count, std::size_t factor) {
    return static_cast<double>(i) / static_cast<double>((sensor_count - 1) * factor);
}

}  // namespace pide::layout
