// pide/spatial_quadrature.hpp - the spatial integral \int_0^1 J(1,y) u(y,t) dy
// from M point sensors, with the transport reconstruction (C++17, constexpr).
//
// Fine nodes y_i = i h, h = 1/((M-1)R), i = 0..(M-1)R (pide/layout.hpp). Node
// i = jR + m (0 <= m < R) lies between sensors j and j+1 and is read from
// sensor j at the time lag m dy/R = m rho T, rho = dy/(R T) <= 1 (transport at
// speed 1: u(y_j + s, t) ~ u(y_j, t - s)). When m rho is not whole the sample
// is interpolated linearly in time between lags floor(m rho) and ceil(m rho).
// The last node (i = (M-1)R, the outlet sensor at lag 0) is returned
// separately: it is folded into the outlet history's lag-0 coefficient.
//
//     \int_0^1 J u dy ~ sum_{l=0}^{L-1} sum_{j=0}^{M-2} s_{l,j} u(y_j, t - l T)
//                       + s_last u(1, t)
//     s_{l,j} = h sum_m w_{jR+m} J(1, y_{jR+m}) q_{m,l}
//
// q_{m,l} is the time-interpolation weight of lag l for node m. L (history
// rows) is 1 without reconstruction, R when dy/T is whole.
#pragma once

#include <cstddef>

#include "pide/layout.hpp"
#include "pide/quadrature.hpp"

namespace pide {

struct SpatialQuadrature {
    Quadrature rule = Quadrature::simpson_alt;
    std::size_t sensor_count = 0;  ///< M, sensors y_j = j/(M-1)
    std::size_t factor = 1;        ///< R, fine nodes per sensor gap
    double lag_per_node = 0.0;     ///< rho = dy/(R T), in periods per fine node
    std::size_t history_rows = 1;  ///< L, sensor history depth in periods (lags 0..L-1)
    std::size_t row_width = 0;     ///< M-1 sensors that carry short histories
};

/// Time lag of fine node m of a gap, split into a whole part and a fraction.
struct NodeLag {
    std::size_t whole = 0;
    double fraction = 0.0;
};

/// A lag in periods split into whole periods and a fraction (a fraction below
/// the whole-number tolerance counts as 0).
constexpr NodeLag split_lag(double lag) {
    const double tolerance = layout::kWholeTolerance * (1.0 + lag);
    NodeLag result;
    result.whole = static_cast<std::size_t>(lag + tolerance);
    result.fraction = lag - static_cast<double>(result.whole);
    if (result.fraction < tolerance) result.fraction = 0.0;
    return result;
}

constexpr NodeLag spatial_node_lag(double lag_per_node, std::size_t m) {
    return split_lag(lag_per_node * static_cast<double>(m));
}

constexpr SpatialQuadrature make_spatial_quadrature(Quadrature rule, std::size_t sensor_count, std::size_t factor,
                                                    double period_s) {
    SpatialQuadrature s;
    s.rule = rule;
    s.sensor_count = sensor_count;
    s.factor = factor == 0 ? 1 : factor;
    s.row_width = sensor_count > 0 ? sensor_count - 1 : 0;
    if (s.factor > 1 && sensor_count > 1) {
        s.lag_per_node = 1.0 / (static_cast<double>(sensor_count - 1) * static_cast<double>(s.factor) * period_s);
        const NodeLag deepest = spatial_node_lag(s.lag_per_node, s.factor - 1);
        s.history_rows = deepest.whole + (deepest.fraction > 0.0 ? 2 : 1);
    }
    return s;
}

constexpr std::size_t spatial_interval_count(const SpatialQuadrature& s) { return (s.sensor_count - 1) * s.factor; }

/// s_{l,j}: coefficient of sensor j (< M-1) at history lag l (< history_rows).
template <class Scalar>
constexpr double spatial_coefficient(const SpatialQuadrature& s, const Scalar* j1, std::size_t lag,
                                     std::size_t sensor) {
    const std::size_t intervals = spatial_interval_count(s);
    const double h = 1.0 / static_cast<double>(intervals);
    double c = 0.0;
    for (std::size_t m = 0; m < s.factor; ++m) {
        const NodeLag node_lag = spatial_node_lag(s.lag_per_node, m);
        double time_weight = 0.0;
        if (node_lag.whole == lag) time_weight = 1.0 - node_lag.fraction;
        if (node_lag.fraction > 0.0 && node_lag.whole + 1 == lag) time_weight = node_lag.fraction;
        if (time_weight == 0.0) continue;
        const std::size_t i = sensor * s.factor + m;
        c += h * quadrature::rule_weight(s.rule, intervals, i) * static_cast<double>(j1[i]) * time_weight;
    }
    return c;
}

/// s_last: coefficient of the outlet sensor u(1, t) (fine node (M-1)R).
template <class Scalar>
constexpr double spatial_outlet_coefficient(const SpatialQuadrature& s, const Scalar* j1) {
    const std::size_t intervals = spatial_interval_count(s);
    return quadrature::rule_weight(s.rule, intervals, intervals) * static_cast<double>(j1[intervals]) /
           static_cast<double>(intervals);
}

}  // namespace pide
