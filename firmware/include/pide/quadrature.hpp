// pide/quadrature.hpp - composite quadrature weights on a uniform grid, and
// the Lagrange pieces used for partial end intervals (C++17, constexpr, no libm).
//
// rule_weight(rule, N, i) is the weight of node i (0..N) of a rule over N equal
// intervals, in units of the step h:  \int_0^{Nh} f ~ h sum_i rule_weight(i) f_i.
//
//   trapezoid    (1/2, 1, ..., 1, 1/2)                               order 2
//   simpson      (1, 4, 2, 4, ..., 2, 4, 1)/3 for even N; odd N >= 3 ends
//                with a 3/8 panel (3, 9, 9, 3)/8 on the last 3 intervals;
//                N = 1 is a trapezoid                                order 4
//   simpson_alt  (17, 59, 43, 49, 48, ..., 48, 49, 43, 59, 17)/48 for
//                N >= 8 (constant interior weight, no alternation);
//                below 8 intervals it falls back to `simpson`        order 4
//
// lagrange_integral(nodes, k, i, a, b) = \int_a^b L_i(s) ds and
// lagrange_value(nodes, k, i, s) = L_i(s) for the Lagrange basis on k <= 4
// distinct nodes.
#pragma once

#include <cstddef>

#include <cstdint>

namespace pide {

/// Quadrature rule of all three integrals of the control law.
enum class Quadrature : std::uint8_t {
    simpson_alt = 0,  ///< alternative extended Simpson h*(17,59,43,49,48,...,48,49,43,59,17)/48
    simpson = 1,      ///< classic composite Simpson (odd interval counts end with a 3/8 panel)
    trapezoid = 2,
};

inline constexpr Quadrature kQuadratures[] = {Quadrature::simpson_alt, Quadrature::simpson, Quadrature::trapezoid};

/// The rule's name in configurations, digests and generated headers.
constexpr const char* quadrature_name(Quadrature rule) {
    switch (rule) {
    case Quadrature::simpson_alt: return "simpson_alt";
    case Quadrature::simpson: return "simpson";
    case Quadrature::trapezoid: return "trapezoid";
    }
    return "";
}

}  // namespace pide

namespace pide::quadrature {

/// Smallest interval count for which simpson_alt uses its own weights.
inline constexpr std::size_t kSimpsonAltMinIntervals = 8;

/// Polynomial degree of the interpolant that closes a partial end interval
/// so that the rule keeps its order (1 for trapezoid, 3 for the Simpson rules).
constexpr std::size_t end_interpolant_degree(Quadrature rule) { return rule == Quadrature::trapezoid ? 1 : 3; }

constexpr double trapezoid_weight(std::size_t intervals, std::size_t node) {
    return (node == 0 || node == intervals) ? 0.5 : 1.0;
}

constexpr double simpson_even_weight(std::size_t intervals, std::size_t node) {
    if (node == 0 || node == intervals) return 1.0 / 3.0;
    return (node % 2 == 1) ? 4.0 / 3.0 : 2.0 / 3.0;
}

constexpr double simpson_weight(std::size_t intervals, std::size_t node) {
    if (intervals == 0) return 0.0;
    if (intervals == 1) return 0.5;
    if (intervals % 2 == 0) return simpson_even_weight(intervals, node);
    const std::size_t simpson_part = intervals - 3;  // even, may be 0
    if (node < simpson_part) return simpson_even_weight(simpson_part, node);
    if (node == simpson_part) return (simpson_part > 0 ? 1.0 / 3.0 : 0.0) + 3.0 / 8.0;
    if (node == intervals) return 3.0 / 8.0;
    return 9.0 / 8.0;
}

constexpr double simpson_alt_weight(std::size_t intervals, std::size_t node) {
    if (intervals < kSimpsonAltMinIntervals) return simpson_weight(intervals, node);
    const std::size_t from_end = node < intervals - node ? node : intervals - node;
    constexpr double kEnd[4] = {17.0 / 48.0, 59.0 / 48.0, 43.0 / 48.0, 49.0 / 48.0};
    return from_end < 4 ? kEnd[from_end] : 1.0;
}

constexpr double rule_weight(Quadrature rule, std::size_t intervals, std::size_t node) {
    switch (rule) {
    case Quadrature::trapezoid: return intervals == 0 ? 0.0 : trapezoid_weight(intervals, node);
    case Quadrature::simpson: return simpson_weight(intervals, node);
    case Quadrature::simpson_alt: return simpson_alt_weight(intervals, node);
    }
    return 0.0;
}

/// L_i(s) for the Lagrange basis on nodes[0..count-1].
constexpr double lagrange_value(const double* nodes, std::size_t count, std::size_t i, double s) {
    double value = 1.0;
    for (std::size_t j = 0; j < count; ++j) {
        if (j != i) value *= (s - nodes[j]) / (nodes[i] - nodes[j]);
    }
    return value;
}

/// \int_a^b L_i(s) ds, exact: the basis polynomial is expanded (degree <= 3).
constexpr double lagrange_integral(const double* nodes, std::size_t count, std::size_t i, double a, double b) {
    double coeff[4] = {1.0, 0.0, 0.0, 0.0};  // coeff[d] multiplies s^d
    std::size_t degree = 0;
    double denominator = 1.0;
    for (std::size_t j = 0; j < count; ++j) {
        if (j == i) continue;
        denominator *= nodes[i] - nodes[j];
        for (std::size_t d = degree + 1; d > 0; --d) coeff[d] = coeff[d - 1] - nodes[j] * coeff[d];
        coeff[0] = -nodes[j] * coeff[0];
        ++degree;
    }
    double integral = 0.0;
    double a_power = a;
    double b_power = b;
    for (std::size_t d = 0; d <= degree; ++d) {
        integral += coeff[d] * (b_power - a_power) / static_cast<double>(d + 1);
        a_power *= a;
        b_power *= b;
    }
    return integral / denominator;
}

}  // namespace pide::quadrature
