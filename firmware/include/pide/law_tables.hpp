// pide/law_tables.hpp - the discrete control law as three FIR coefficient
// tables, built from the raw gain tables (C++17, constexpr; the same builders
// run at compile time for pide::Controller and at run time on the host).
//
//     U_k (1 - c_0) = sum_{l<L_s} sum_{j<M-1} s_{l,j} u(y_j, t_k - l T)     spatial, J(1,.)
//                   + sum_{l<L_o} o_l u(1, t_k - l T)                        outlet,  G(1,.)/D2
//                   + sum_{1<=l<L_i} c_l U_{k-l}                              input,   J(.,0)
//
// s: spatial_quadrature.hpp (lag-major, rows of M-1 sensors); o and c:
// delay_quadrature.hpp, o_0 also carries the spatial weight of the outlet
// sensor. The generator's correction tables, finished coefficients, are added
// to s and o: the source-term correction of the reconstruction
// (source_correction.hpp) and the hold-midpoint correction, which evaluates
// the spatial and outlet terms on the state at t_k + T/2
// (hold_midpoint.hpp), whose input term integrates the held staircase over its
// cells at t_k + T/2 (input_coefficient). The outlet history is long enough for the lags they
// read (L_o = max(outlet quadrature history, correction length)). The lag-0 input term is solved exactly: U_k = A / (1 - c_0), so only
// implicit_gain = 1/(1 - c_0) is stored, and the input table starts at lag 1.
//
//   spatial [L_s][M-1]   outlet [L_o]   input [L_i - 1] (lags 1..L_i-1)
#pragma once

#include <cstddef>

#include "pide/delay_quadrature.hpp"
#include "pide/quadrature.hpp"
#include "pide/spatial_quadrature.hpp"

namespace pide {

struct LawShape {
    // Outlet feedback (pide::law_shape of its settings) has no sensor rows (spatial.row_width
    // 0) and uses only history_length of outlet (L_y, the k_y taps) and input (L_u, the k_u
    // taps); their rule, grid and end weights are unused.
    SpatialQuadrature spatial{};
    DelayQuadrature outlet{};  ///< the state delay D2, kernel G(1, 1 - lag/D2)/D2
    DelayQuadrature input{};   ///< the input delay D1, kernel J(lag/D1, 0)
    double period_s = 0.0;
    double state_delay_s = 0.0;
    bool source_correction = false;            ///< the reconstruction's source-term correction (R > 1)
    bool hold_midpoint = false;                ///< the state terms at t_k + T/2 (hold_midpoint.hpp)
    std::size_t outlet_correction_length = 0;  ///< 0: no correction tables
    // With hold_midpoint the samples are read as the mean of the two sides of the held
    // input's jumps (jump_history.hpp):
    std::size_t inlet_lag = 0;    ///< N = D1/T: the input lag that enters the plant now
    std::size_t jump_stride = 0;  ///< q = dy/T: periods a jump takes from one sensor to the next
    std::size_t jump_slots = 0;   ///< J = (1 + D2)/T + R half jumps kept; 0 without hold_midpoint

    /// The header carries correction tables (finished coefficients added to the spatial and outlet ones).
    constexpr bool has_correction() const { return outlet_correction_length > 0; }
    constexpr std::size_t sensor_count() const { return spatial.sensor_count; }
    constexpr std::size_t spatial_tap_count() const { return spatial.history_rows * spatial.row_width; }
    constexpr std::size_t outlet_tap_count() const {
        return outlet.history_length > outlet_correction_length ? outlet.history_length : outlet_correction_length;
    }
    /// Entries of the generated correction tables (0 when the correction is off).
    constexpr std::size_t spatial_correction_length() const { return has_correction() ? spatial_tap_count() : 0; }
    constexpr std::size_t input_tap_count() const { return input.history_length - 1; }
    constexpr std::size_t tap_count() const { return spatial_tap_count() + outlet_tap_count() + input_tap_count(); }
    /// Jump-history lag of the outlet sample's jump: (1 + D1)/T - N = 1/T (0 without hold_midpoint).
    constexpr std::size_t outlet_jump_history_lag() const {
        return jump_slots > 0 ? jump_stride * (sensor_count() - 1) : 0;
    }
    /// Entries of the jump correction: the half jumps at jump lags (1 + D2)/T + m, m < R.
    constexpr std::size_t jump_correction_length() const { return jump_slots > 0 ? spatial.factor : 0; }
    /// Jump lag of the outlet sample at lag D2/T, the first the jump correction weighs.
    constexpr std::size_t jump_end_lag() const { return jump_slots > 0 ? jump_slots - spatial.factor : 0; }
};

/// hold_midpoint needs every jump of the held input on a sample: D1 = N T, D2 = L T (L >= 2)
/// and the sensor spacing dy = q T with the reconstruction on the grid of spacing T (R = q).
constexpr bool hold_midpoint_fits(std::size_t sensor_count, std::size_t reconstruction_factor, double period_s,
                                  double input_delay_s, double state_delay_s) {
    if (sensor_count < 2 || !(period_s > 0.0)) return false;
    const double spacing_s = 1.0 / static_cast<double>(sensor_count - 1);
    return layout::whole_periods(input_delay_s, period_s) >= 1 && layout::whole_periods(state_delay_s, period_s) >= 2 &&
           layout::whole_periods(spacing_s, period_s) == reconstruction_factor;
}

/// Outlet-history lags the source-term correction reads: u(1, t - D2 - s) for
/// the deepest fine-node offset s = (R-1) dy/R, interpolated linearly in time.
/// 0 without reconstruction (R = 1), where there is nothing to correct.
constexpr std::size_t source_correction_outlet_length(const SpatialQuadrature& spatial, double period_s,
                                                      double state_delay_s) {
    if (spatial.factor < 2) return 0;
    const NodeLag deepest =
        split_lag(state_delay_s / period_s + spatial.lag_per_node * static_cast<double>(spatial.factor - 1));
    return deepest.whole + (deepest.fraction > 0.0 ? 2 : 1);
}

/// What a law's shape is made from (the header's settings that size the law).
struct LawShapeSpec {
    Quadrature rule = Quadrature::simpson_alt;
    std::size_t sensor_count = 0;           ///< M >= 2
    std::size_t reconstruction_factor = 1;  ///< R (1: point sensors only)
    double period_s = 0.0;                  ///< T
    double input_delay_s = 0.0;             ///< D1
    double state_delay_s = 0.0;             ///< D2
    bool source_correction = false;         ///< asked for: applies only with R > 1
    bool hold_midpoint = false;             ///< asked for: applies only where hold_midpoint_fits
};

constexpr LawShape make_law_shape(const LawShapeSpec& spec) {
    LawShape shape;
    shape.spatial = make_spatial_quadrature(spec.rule, spec.sensor_count, spec.reconstruction_factor, spec.period_s);
    shape.outlet = make_delay_quadrature(spec.rule, spec.state_delay_s, spec.period_s);
    shape.input = make_delay_quadrature(spec.rule, spec.input_delay_s, spec.period_s);
    shape.period_s = spec.period_s;
    shape.state_delay_s = spec.state_delay_s;
    shape.source_correction = spec.source_correction && shape.spatial.factor > 1;
    shape.hold_midpoint =
        spec.hold_midpoint && hold_midpoint_fits(spec.sensor_count, shape.spatial.factor, spec.period_s,
                                                 spec.input_delay_s, spec.state_delay_s);
    if (shape.source_correction)
        shape.outlet_correction_length =
            source_correction_outlet_length(shape.spatial, spec.period_s, spec.state_delay_s);
    if (shape.hold_midpoint) {
        // The midpoint correction weighs outlet lags 0..D2/T, the plain outlet history.
        if (shape.outlet.history_length > shape.outlet_correction_length)
            shape.outlet_correction_length = shape.outlet.history_length;
        shape.inlet_lag = layout::whole_periods(spec.input_delay_s, spec.period_s);
        shape.jump_stride = shape.spatial.factor;
        shape.jump_slots = layout::whole_periods(1.0 + spec.state_delay_s, spec.period_s) + shape.spatial.factor;
    }
    return shape;
}

/// out[l * (M-1) + j] = s_{l,j}; j1 has (M-1)R + 1 entries; correction (same
/// layout, spatial_correction_length() entries) is read only when the shape has
/// the source-term correction. One pass over the (M-1)R fine nodes: node m of
/// gap j feeds lags floor(m rho) and floor(m rho) + 1, which never decrease
/// with m, so each sensor keeps two open sums (lags `next` and `next` + 1) and
/// writes a lag once no later node can reach it. Each s_{l,j} adds its terms in
/// increasing m, as spatial_coefficient() does.
template <class Scalar, class TableScalar>
constexpr void build_spatial_coefficients(const LawShape& shape, const TableScalar* j1, Scalar* out,
                                          const TableScalar* correction = nullptr) {
    const SpatialQuadrature& s = shape.spatial;
    const std::size_t intervals = spatial_interval_count(s);
    const double h = 1.0 / static_cast<double>(intervals);
    for (std::size_t j = 0; j < s.row_width; ++j) {
        std::size_t next = 0;
        double open[2] = {0.0, 0.0};
        auto close_lag = [&]() {
            const std::size_t k = next * s.row_width + j;
            double c = open[0];
            if (shape.has_correction()) c += static_cast<double>(correction[k]);
            out[k] = static_cast<Scalar>(c);
            open[0] = open[1];
            open[1] = 0.0;
            ++next;
        };
        for (std::size_t m = 0; m < s.factor; ++m) {
            const NodeLag node_lag = spatial_node_lag(s.lag_per_node, m);
            while (next < node_lag.whole) close_lag();
            const std::size_t i = j * s.factor + m;
            const double term = h * quadrature::rule_weight(s.rule, intervals, i) * static_cast<double>(j1[i]);
            open[0] += term * (1.0 - node_lag.fraction);
            if (node_lag.fraction > 0.0) open[1] += term * node_lag.fraction;
        }
        while (next < s.history_rows) close_lag();
    }
}

/// out[l] = o_l, l = 0..outlet_tap_count()-1; g1 has outlet node_count entries;
/// correction has outlet_correction_length entries (read only when it is > 0).
template <class Scalar, class TableScalar>
constexpr void build_outlet_coefficients(const LawShape& shape, const TableScalar* g1, const TableScalar* j1,
                                         Scalar* out, const TableScalar* correction = nullptr) {
    const double scale = 1.0 / shape.state_delay_s;
    for (std::size_t lag = 0; lag < shape.outlet_tap_count(); ++lag) {
        double c =
            lag < shape.outlet.history_length ? delay_coefficient(shape.outlet, shape.period_s, scale, g1, lag) : 0.0;
        if (lag < shape.outlet_correction_length) c += static_cast<double>(correction[lag]);
        if (lag == 0) c += spatial_outlet_coefficient(shape.spatial, j1);
        out[lag] = static_cast<Scalar>(c);
    }
}

/// c_l of the input term. With hold_midpoint, the integral over the hold cells at t_k + T/2:
/// U_{k-l} is held over lags [(l - 1/2) T, (l + 1/2) T], cut to [0, T/2] at l = 0 and to
/// [D1 - T/2, D1] at l = N, each cell integrated from the samples K_m = J(m T/D1, 0) of J(., 0),
///     T (K_{l-1} + 22 K_l + K_{l+1}) / 24,   T (8 K_0 + 5 K_1 - K_2) / 24 (and mirrored at l = N),
/// exact for cubic (half cells: quadratic) K, so the staircase the hold makes is integrated with
/// no end effect when a large step of it meets an end of the window (N = 1: linear, (3 K_0 + K_1) T/8).
/// Else delay_coefficient with the configuration's rule.
template <class TableScalar>
constexpr double input_coefficient(const LawShape& shape, const TableScalar* j0, std::size_t lag) {
    if (!shape.hold_midpoint) return delay_coefficient(shape.input, shape.period_s, 1.0, j0, lag);
    const std::size_t n = shape.input.grid.whole_lags;
    const auto k = [&](std::size_t m) { return static_cast<double>(j0[m]); };
    const double t = shape.period_s;
    if (n == 1) return lag == 0 ? t * (3.0 * k(0) + k(1)) / 8.0 : t * (k(0) + 3.0 * k(1)) / 8.0;
    if (lag == 0) return t * (8.0 * k(0) + 5.0 * k(1) - k(2)) / 24.0;
    if (lag == n) return t * (8.0 * k(n) + 5.0 * k(n - 1) - k(n - 2)) / 24.0;
    return t * (k(lag - 1) + 22.0 * k(lag) + k(lag + 1)) / 24.0;
}

/// out[l-1] = c_l, l = 1..input_tap_count(); j0 has input node_count entries.
template <class Scalar, class TableScalar>
constexpr void build_input_coefficients(const LawShape& shape, const TableScalar* j0, Scalar* out) {
    for (std::size_t lag = 1; lag <= shape.input_tap_count(); ++lag)
        out[lag - 1] = static_cast<Scalar>(input_coefficient(shape, j0, lag));
}

}  // namespace pide
