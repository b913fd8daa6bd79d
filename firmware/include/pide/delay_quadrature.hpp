// pide/delay_quadrature.hpp - quadrature of a delay integral over sampled history
// (C++17, constexpr, no libm).
//
//     I = \int_0^D k(lag) h(t - lag) dlag   ~   sum_l  c_l  h(t - l T),  l = 0 .. L-1
//
// Table nodes are those of pide::layout::delay_grid: lags 0, T, ..., nT and,
// when e = D/T - n > 0, the end node D. The rule (quadrature.hpp) covers
// [0, nT]; the partial interval [nT, D] is integrated exactly for the
// interpolant (degree 1 for trapezoid, 3 otherwise) through the last whole
// nodes and the end node, so the rule keeps its order. The history has no
// sample at lag D: h(t - D) is interpolated (same degree) from the samples at
// lags n-1, n, n+1, n+2 (cubic; lags 0..3 when n = 0) or n, n+1 (linear).
//
//   lag/T:  0    1    2   ...   n-1   n  n+e n+1  n+2
//   nodes:  w0   w1   w2  ...   .     .   wD           <- rule + end interpolant
//   hist:   h0   h1   h2  ...  h_n-1 h_n  *  h_n+1 h_n+2   (* = interpolated)
//
// c_l = T scale (w_l k_l [l <= n] + w_D k_D p_l), with p_l the interpolation
// weight of history lag l at lag D; L = history_length.
#pragma once

#include <cstddef>

#include "pide/layout.hpp"
#include "pide/quadrature.hpp"

namespace pide {

struct DelayQuadrature {
    Quadrature rule = Quadrature::simpson_alt;
    layout::DelayGrid grid{};
    bool has_end_node = false;
    std::size_t history_length = 0;    ///< history samples the integral reads (lags 0..L-1)
    std::size_t end_first_node = 0;    ///< first whole node of the end interpolant
    std::size_t interp_first_lag = 0;  ///< first history lag interpolated at lag D
    std::size_t interp_count = 0;      ///< 0, 2 or 4
    double interp_weight[4] = {0.0, 0.0, 0.0, 0.0};
};

constexpr DelayQuadrature make_delay_quadrature(Quadrature rule, double delay_s, double period_s) {
    DelayQuadrature q;
    q.rule = rule;
    q.grid = layout::delay_grid(delay_s, period_s);
    q.has_end_node = q.grid.end_fraction > 0.0;
    const std::size_t n = q.grid.whole_lags;
    if (!q.has_end_node) {
        q.history_length = n + 1;
        return q;
    }
    const std::size_t degree = quadrature::end_interpolant_degree(rule);
    q.end_first_node = n >= degree - 1 ? n - (degree - 1) : 0;
    if (degree == 1) {
        q.interp_first_lag = n;
        q.interp_count = 2;
    } else {
        q.interp_first_lag = n >= 1 ? n - 1 : 0;
        q.interp_count = 4;
    }
    double lags[4] = {0.0, 0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < q.interp_count; ++i)
        lags[i] = static_cast<double>(q.interp_first_lag + i) - static_cast<double>(n);
    for (std::size_t i = 0; i < q.interp_count; ++i)
        q.interp_weight[i] = quadrature::lagrange_value(lags, q.interp_count, i, q.grid.end_fraction);
    q.history_length = q.interp_first_lag + q.interp_count;
    return q;
}

/// Weight of table node m (0 .. node_count-1), in units of T.
constexpr double delay_node_weight(const DelayQuadrature& q, std::size_t m) {
    const std::size_t n = q.grid.whole_lags;
    double weight = m <= n ? quadrature::rule_weight(q.rule, n, m) : 0.0;
    if (!q.has_end_node || m < q.end_first_node) return weight;
    double nodes[4] = {0.0, 0.0, 0.0, 0.0};
    const std::size_t count = n - q.end_first_node + 2;
    for (std::size_t i = 0; i + 1 < count; ++i)
        nodes[i] = static_cast<double>(q.end_first_node + i) - static_cast<double>(n);
    nodes[count - 1] = q.grid.end_fraction;
    weight += quadrature::lagrange_integral(nodes, count, m - q.end_first_node, 0.0, q.grid.end_fraction);
    return weight;
}

/// Coefficient c_l of history lag l (see the header comment); table has node_count entries.
template <class Scalar>
constexpr double delay_coefficient(const DelayQuadrature& q, double period_s, double scale, const Scalar* table,
                                   std::size_t lag) {
    const std::size_t n = q.grid.whole_lags;
    double c = 0.0;
    if (lag <= n) c += delay_node_weight(q, lag) * static_cast<double>(table[lag]);
    if (q.has_end_node && lag >= q.interp_first_lag && lag < q.interp_first_lag + q.interp_count) {
        c +=
            delay_node_weight(q, n + 1) * static_cast<double>(table[n + 1]) * q.interp_weight[lag - q.interp_first_lag];
    }
    return c * period_s * scale;
}

}  // namespace pide
