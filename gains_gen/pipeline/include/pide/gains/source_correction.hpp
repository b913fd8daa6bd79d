// pide/gains/source_correction.hpp - the source-term correction of the
// transport reconstruction, precomputed from c and f by gains_gen (the header
// carries the result; the firmware adds it in pide/law_tables.hpp).
//
// Along the characteristic through fine node y_i = y_j + s (s = m dy/R,
// 0 < m < R, read from sensor j at the time lag s):
//
//     u(y_j + s, t) = u(y_j, t - s) + \int_0^s S(y_j + sigma, t - s + sigma) dsigma
//     S(x, tau)     = c(x) u(1, tau - D2) + \int_x^1 f(x, eta) u(eta, tau) deta
//
// The plain reconstruction drops the integral (error O(dy)). The trapezoid
// rule along the characteristic keeps it with local error O(s^3):
//
//     corr_i = (s/2) [ S(y_j, t - s) + S(y_j + s, t) ]
//
// Every term is a sample the controller already keeps: u(1, t - D2 - s) and
// u(1, t - D2) from the outlet history (linear in time between its samples),
// the eta-integral at t - s from the sensor rows at lag s (the same time
// interpolation as the plain reconstruction), and at t from the current row.
// The eta-integrals use the piecewise-linear interpolant of the M sensors:
//
//     \int_x^1 f(x, eta) u(eta) deta ~ sum_k a_k(x) u(y_k),
//     a_k(x) = \int_x^1 f(x, eta) phi_k(eta) deta      (phi_k: hat of sensor k,
//                                                      3-point Gauss per gap)
//
// Weighted by the node's weight W_i = h w_i J(1, y_i) of the spatial rule, the
// corrections sum to two tables with the layout of the law's own tables:
//
//     spatial [L_s][M-1]   added to s_{l,k}  (lags 0..L_s-1, sensors 0..M-2)
//     outlet  [L_c]        added to o_l      (lags 0..L_c-1, L_c covers D2 + dy)
//
// L_c = source_correction_outlet_length (law_tables.hpp). Without
// reconstruction (R = 1) both tables are empty.
#pragma once

#include <cstddef>
#include <vector>

#include "pide/law_tables.hpp"
#include "pide/quadrature.hpp"
#include "pide/spatial_quadrature.hpp"

namespace pide::gains {

struct SourceCorrectionTables {
    std::vector<double> spatial;  ///< [L_s * (M-1)], lag-major like the spatial coefficients
    std::vector<double> outlet;   ///< [L_c], outlet-history lags 0..L_c-1
    std::vector<double> jump;     ///< [R] with hold_midpoint: half jumps at jump lags (1 + D2)/T + m
};

namespace detail {

/// a_k(x) = \int_x^1 f(x, eta) phi_k(eta) deta for the hats of M uniform sensors.
template <class KernelF>
void hat_integrals(KernelF& f, double x, std::size_t sensor_count, std::vector<double>& a) {
    constexpr double kGaussOffset = 0.3872983346207417;  // sqrt(3/5)/2
    constexpr double kGaussNodes[3] = {0.5 - kGaussOffset, 0.5, 0.5 + kGaussOffset};
    constexpr double kGaussWeights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
    a.assign(sensor_count, 0.0);
    const double dy = 1.0 / static_cast<double>(sensor_count - 1);
    for (std::size_t g = 0; g + 1 < sensor_count; ++g) {
        const double left = static_cast<double>(g) * dy;
        const double right = static_cast<double>(g + 1) * dy;
        const double lo = x > left ? x : left;
        if (right <= lo) continue;
        for (std::size_t q = 0; q < 3; ++q) {
            const double eta = lo + (right - lo) * kGaussNodes[q];
            const double weight = (right - lo) * kGaussWeights[q] * f(x, eta);
            a[g] += weight * (right - eta) / dy;
            a[g + 1] += weight * (eta - left) / dy;
        }
    }
}

/// Adds value at a lag in periods, split linearly between the two neighbouring samples.
inline void add_at_lag(std::vector<double>& table, double lag_periods, double value) {
    const NodeLag lag = split_lag(lag_periods);
    table[lag.whole] += (1.0 - lag.fraction) * value;
    if (lag.fraction > 0.0) table[lag.whole + 1] += lag.fraction * value;
}

}  // namespace detail

/// The correction tables for a shape (sized by it: empty when it has no
/// correction; zero unless it has source_correction); with hold_midpoint, j1 is the
/// node kernel of hold_midpoint_node_kernel (the midpoint law's node weights);
/// j1 holds (M-1)R + 1 values J(1, y_i); c(x) and f(x, eta) (x <= eta) the plant.
template <class TableScalar, class KernelC, class KernelF>
SourceCorrectionTables build_source_correction(const LawShape& shape, const TableScalar* j1, KernelC&& c, KernelF&& f) {
    SourceCorrectionTables out;
    const SpatialQuadrature& s = shape.spatial;
    if (!shape.has_correction()) return out;
    out.spatial.assign(shape.spatial_correction_length(), 0.0);
    out.outlet.assign(shape.outlet_correction_length, 0.0);
    out.jump.assign(shape.jump_correction_length(), 0.0);
    if (!shape.source_correction) return out;
    const std::size_t sensors = s.sensor_count;
    const std::size_t intervals = spatial_interval_count(s);
    const double h = 1.0 / static_cast<double>(intervals);
    const double dy = 1.0 / static_cast<double>(sensors - 1);
    const double state_delay_periods = shape.state_delay_s / shape.period_s;
    std::vector<double> at_sensor, at_node;
    for (std::size_t j = 0; j + 1 < sensors; ++j) {
        const double y_j = static_cast<double>(j) * dy;
        detail::hat_integrals(f, y_j, sensors, at_sensor);
        const double c_j = c(y_j);
        for (std::size_t m = 1; m < s.factor; ++m) {
            const std::size_t i = j * s.factor + m;
            const double offset = static_cast<double>(m) * h;
            const double half =
                0.5 * offset * h * quadrature::rule_weight(s.rule, intervals, i) * static_cast<double>(j1[i]);
            const double node_lag = s.lag_per_node * static_cast<double>(m);
            const NodeLag row_lag = spatial_node_lag(s.lag_per_node, m);
            // S(y_j, t - s): outlet at lag D2 + s, sensors at lag s. With hold_midpoint (whole node
            // lags) the c part is the trapezoid over every outlet sample of [D2, D2 + s] instead:
            // exact, up to its two ends, for the staircase the held input's jumps make there.
            const double weight = h * quadrature::rule_weight(s.rule, intervals, i) * static_cast<double>(j1[i]);
            if (shape.hold_midpoint) {
                for (std::size_t p = 0; p < m; ++p) {
                    const double lag = state_delay_periods + static_cast<double>(m - p);
                    detail::add_at_lag(out.outlet, lag, 0.5 * h * weight * c(y_j + static_cast<double>(p) * h));
                    detail::add_at_lag(out.outlet, lag - 1.0,
                                       0.5 * h * weight * c(y_j + static_cast<double>(p + 1) * h));
                }
                // The window's ends on their one-sided values: the older side z - h at lag D2/T,
                // the newer z + h at lag D2/T + m (jump lags (1 + D2)/T and (1 + D2)/T + m).
                out.jump[0] -= 0.5 * h * weight * c(y_j + offset);
                out.jump[m] += 0.5 * h * weight * c_j;
            } else {
                detail::add_at_lag(out.outlet, state_delay_periods + node_lag, half * c_j);
            }
            for (std::size_t k = 0; k + 1 < sensors; ++k) {
                const double value = half * at_sensor[k];
                out.spatial[row_lag.whole * s.row_width + k] += (1.0 - row_lag.fraction) * value;
                if (row_lag.fraction > 0.0)
                    out.spatial[(row_lag.whole + 1) * s.row_width + k] += row_lag.fraction * value;
            }
            detail::add_at_lag(out.outlet, node_lag, half * at_sensor[sensors - 1]);
            // S(y_j + s, t): outlet at lag D2, sensors now.
            const double x = y_j + offset;
            if (!shape.hold_midpoint) detail::add_at_lag(out.outlet, state_delay_periods, half * c(x));
            detail::hat_integrals(f, x, sensors, at_node);
            for (std::size_t k = 0; k + 1 < sensors; ++k) out.spatial[k] += half * at_node[k];
            out.outlet[0] += half * at_node[sensors - 1];
        }
    }
    return out;
}

}  // namespace pide::gains
