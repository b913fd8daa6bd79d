// pide/gains/hold_midpoint.hpp - the state terms of the law on the state at
// t_k + T/2, the middle of the hold (docs/numerics.md section 8).
//
// The held input U_k acts over [t_k, t_k + T). The input-history term with its
// implicit lag 0 stands for the middle of that interval; the spatial and
// outlet terms must describe the same instant. Field and outlet history are
// one line, eta = y on the field and eta = 1 + sigma for u(1, t - sigma),
// carried at speed 1 by the transport, with the law's kernel
//
//     Jx(eta) = J(1, eta)                   0 <= eta <= 1
//             = G(1, 1 - (eta - 1)/D2)/D2   1 <  eta <= 1 + D2
//
// sampled every T (hold_midpoint_fits: D1 = N T, D2 = L T, dy = R T): node m
// at eta_m = m T is the reconstructed field node m (m < 1/T) or the outlet
// sample of lag m - 1/T. The controller weighs each node on z_m, the mean of
// the two sides of the held input's jump that sits exactly on it (jump_history.hpp).
// The held input's staircase between two nodes is then the mean of its ends,
// and half a period later the cell upstream of node m has moved onto it, so
//
//     U_state(t_k + T/2) = T sum_{m < L_x} Jx(eta_m + T/2) z_m                  (a)
//                        + (T/2) T sum'_{m <= 1/T} a(eta_m) z_m                  (b)
//                        + (T/2) G(1,0)/D2 u(1, t_k - D2)                        (c)
//                        + O(T^2),                          L_x = (1 + D2)/T,
//
// (sum': the trapezoid over the field, half weight at m = 0 and at the outlet sample m = 1/T),
// with the source S(x, t) = c(x) u(1, t - D2) + \int_x^1 f(x, th) u(th, t) dth
// integrated over the half period along the characteristics:
// (T/2) \int J(1, y) S(y, t) dy, a(th) = \int_0^th J(1, y) f(y, th) dy and
// \int J(1, y) c(y) dy = G(1,0)/D2. (a) is exact for the staircase: node 0 carries
// the inlet strip the half period lets in, the last node (lag D2/T) has weight 0
// in (a), and its one-sided value z + h enters (c) (the controller adds the
// half jump h, end_jump_gain of controller_core.hpp; the table holds (c) on z).
// The smooth part of the state is integrated by the rectangle rule on the shifted
// kernel, which the half-period shift makes second order.
//
// The header keeps the raw kernel tables; the correction tables hold the
// difference between these weights and the plain law's (law_tables.hpp), in
// their layout:
//
//     spatial [L_s][M-1]   += s(k) - s(j1),   k_i = (T Jx(eta_i + T/2) + T^2/2 a(eta_i)) / (h w_i)
//     outlet  [L_o]        += o_mid - o(g1) + (s_last(k) - s_last(j1)) [l = 0]
//                             o_mid[l] = T Jx(1 + l T + T/2) for 1 <= l < L, (T/2) G(1,0)/D2 at l = L
//
// (k is the node kernel the plain builder turns into the same weights.)
#pragma once

#include <cstddef>
#include <vector>

#include "pide/delay_quadrature.hpp"
#include "pide/gains/source_correction.hpp"
#include "pide/law_tables.hpp"
#include "pide/quadrature.hpp"
#include "pide/spatial_quadrature.hpp"

namespace pide::gains {

namespace detail {

/// \int_lo^hi g(y) dy by 3-point Gauss-Legendre on panels no wider than 1/64.
template <class Integrand>
double gauss_integral(Integrand&& g, double lo, double hi) {
    constexpr double kOffset = 0.3872983346207417;  // sqrt(3/5)/2
    constexpr double kNodes[3] = {0.5 - kOffset, 0.5, 0.5 + kOffset};
    constexpr double kWeights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
    if (!(hi > lo)) return 0.0;
    const auto panels = static_cast<std::size_t>((hi - lo) * 64.0) + 1;
    const double width = (hi - lo) / static_cast<double>(panels);
    double sum = 0.0;
    for (std::size_t p = 0; p < panels; ++p)
        for (std::size_t q = 0; q < 3; ++q)
            sum += width * kWeights[q] * g(lo + width * (static_cast<double>(p) + kNodes[q]));
    return sum;
}

/// Jx(eta): J(1, eta) on the field, G(1, 1 - (eta - 1)/D2)/D2 on the outlet history.
template <class KernelJ1, class KernelG1>
double kernel_line(const LawShape& shape, KernelJ1&& j1_at, KernelG1&& g1_at, double eta) {
    if (eta <= 1.0) return static_cast<double>(j1_at(eta));
    const double y = 1.0 - (eta - 1.0) / shape.state_delay_s;
    return static_cast<double>(g1_at(y > 0.0 ? y : 0.0)) / shape.state_delay_s;
}

}  // namespace detail

/// Which parts of the midpoint law to build (all of them in the product; the error budget
/// test builds each without one part to show that part matters).
struct HoldMidpointParts {
    bool shift = true;   ///< (a) on Jx(eta + T/2); false: on Jx(eta)
    bool source = true;  ///< (b) and (c)
};

/// The midpoint law's field weights as a node kernel k of the plain builders (h w_i k_i is the
/// weight of fine node i): T Jx(eta_i + T/2) + T^2/2 a(eta_i). j1_at(y) = J(1, y), g1_at(y) = G(1, y)
/// on [0, 1]; f(x, th) (x <= th) the plant's.
template <class KernelJ1, class KernelG1, class KernelF>
std::vector<double> hold_midpoint_node_kernel(const LawShape& shape, KernelJ1&& j1_at, KernelG1&& g1_at, KernelF&& f,
                                              HoldMidpointParts parts = {}) {
    const SpatialQuadrature& s = shape.spatial;
    const double half = 0.5 * shape.period_s;
    const double shift = parts.shift ? half : 0.0;
    const std::size_t intervals = spatial_interval_count(s);
    const double h = 1.0 / static_cast<double>(intervals);  // = T
    std::vector<double> node_kernel(intervals + 1);
    for (std::size_t i = 0; i <= intervals; ++i) {
        const double y = static_cast<double>(i) * h;
        // (b) by the trapezoid over the field's nodes: half weight at its ends (the outlet sample at i = intervals).
        const double end_factor = i == 0 || i == intervals ? 0.5 : 1.0;
        const double source =
            parts.source
                ? end_factor * detail::gauss_integral([&](double eta) { return j1_at(eta) * f(eta, y); }, 0.0, y)
                : 0.0;
        const double weight = h * (detail::kernel_line(shape, j1_at, g1_at, y + shift) + half * source);
        node_kernel[i] = weight / (h * quadrature::rule_weight(s.rule, intervals, i));
    }
    return node_kernel;
}

/// Adds the hold-midpoint weights of a shape with jump_slots > 0 to correction tables sized by
/// the shape (build_source_correction, given node_kernel). j1 and g1 are the tables as the header
/// stores them (the plain coefficients are built from them); node_kernel is
/// hold_midpoint_node_kernel's; g1_at(y) = G(1, y) on [0, 1].
template <class KernelJ1, class KernelG1>
void add_hold_midpoint(const LawShape& shape, const std::vector<double>& j1, const std::vector<double>& g1,
                       const std::vector<double>& node_kernel, KernelJ1&& j1_at, KernelG1&& g1_at,
                       SourceCorrectionTables& tables, HoldMidpointParts parts = {}) {
    if (shape.jump_slots == 0) return;
    const SpatialQuadrature& s = shape.spatial;
    const double period = shape.period_s;
    const double d2 = shape.state_delay_s;
    const double shift = parts.shift ? 0.5 * period : 0.0;
    LawShape plain = shape;  // the builders without the correction tables
    plain.outlet_correction_length = 0;
    std::vector<double> midpoint(shape.spatial_tap_count()), plain_weights(shape.spatial_tap_count());
    build_spatial_coefficients(plain, node_kernel.data(), midpoint.data());
    build_spatial_coefficients(plain, j1.data(), plain_weights.data());
    for (std::size_t k = 0; k < midpoint.size(); ++k) tables.spatial[k] += midpoint[k] - plain_weights[k];

    const std::size_t last = shape.outlet.grid.whole_lags;  // L = D2/T
    for (std::size_t lag = 0; lag < shape.outlet.history_length; ++lag)
        tables.outlet[lag] -= delay_coefficient(shape.outlet, period, 1.0 / d2, g1.data(), lag);
    for (std::size_t lag = 1; lag < last; ++lag)
        tables.outlet[lag] +=
            period * detail::kernel_line(shape, j1_at, g1_at, 1.0 + static_cast<double>(lag) * period + shift);
    // (c) on the one-sided value z + h of the sample leaving the history: its weight on z here,
    // on h in the jump correction (jump lag (1 + D2)/T).
    if (parts.source) {
        tables.outlet[last] += 0.5 * period * static_cast<double>(g1_at(0.0)) / d2;
        tables.jump[0] += 0.5 * period * static_cast<double>(g1_at(0.0)) / d2;
    }
    tables.outlet[0] += spatial_outlet_coefficient(s, node_kernel.data()) - spatial_outlet_coefficient(s, j1.data());
}

}  // namespace pide::gains
