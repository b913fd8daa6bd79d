// Where J has kinks (jumps of its first derivative), for interpolation that
// does not reach across them (docs/numerics.md section 3).
//
// J is transported along the characteristics y + D1 s = c. Its boundary data
// J(0,y) = K(0,y), J(s,1) = G(s,1)/D2 have corners where the characteristic
// constant is
//
//     c = 1        the corner (s, y) = (0, 1) of the two data
//     c = D2       D2 < 1: K(0,y) at y = D2 (K(x,1) = Fb(x + D2)/D2 vanishes beyond x = 1 - D2)
//                  D2 > 1: G(s,1) = Fb(D2 - D1 s) at s = (D2 - 1)/D1 (starts from Fb(1) = 0)
//     c = 1 + D2   G(s,1) switches from F(0, 1 - r s) to Gam(s - D2/D1) at s = D2/D1
//
// so J(s, .) has kinks at y = c - D1 s and J(., 0) at s = c/D1. Fb and Gam are
// integrals of kinked rows (c(0) = c(1) = 0) and have continuous first
// derivatives. The kinks are on nodes of every grid with N D2 whole (and of
// J(1, .) when N D1 is whole as well); elsewhere they fall inside cells, where
// an interpolant across them is only first order.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace pide::solver::detail {

constexpr double kKinkSlack = 1e-6;  // [cells] a kink this close to a node is on it

/// The characteristic constants c of the kink lines y + D1 s = c.
inline std::array<double, 3> j_kink_constants(double state_delay_s) {
    return {1.0, state_delay_s, 1.0 + state_delay_s};
}

/// Kinks of the row J(s, .) strictly inside (0, 1), ascending: y = c - D1 s.
inline std::vector<double> j_row_kinks(double input_delay_s, double state_delay_s, double s) {
    std::vector<double> kinks;
    for (double c : j_kink_constants(state_delay_s)) {
        const double y = c - input_delay_s * s;
        if (y > 0.0 && y < 1.0) kinks.push_back(y);
    }
    std::sort(kinks.begin(), kinks.end());
    return kinks;
}

/// Kinks of J(., 0) strictly inside (0, 1), ascending: s = c/D1.
inline std::vector<double> j0_kinks(double input_delay_s, double state_delay_s) {
    std::vector<double> kinks;
    for (double c : j_kink_constants(state_delay_s)) {
        const double s = c / input_delay_s;
        if (s > 0.0 && s < 1.0) kinks.push_back(s);
    }
    std::sort(kinks.begin(), kinks.end());
    return kinks;
}

/// Widths of the narrowest table pieces, as differences of characteristic
/// constants (a piece of width g spans N g cells of J(1,.) or levels of J(.,0)):
/// |c - c'| between kinks, and |c - e| to the ends e = D1, 1 + D1 (y = 0, 1 at
/// s = 1) and e = 0 (s = 0 at y = 0); coincident pairs (within 1e-12) excluded.
inline std::vector<double> kink_gaps(double input_delay_s, double state_delay_s) {
    const auto constants = j_kink_constants(state_delay_s);
    const std::array<double, 3> ends{0.0, input_delay_s, 1.0 + input_delay_s};
    std::vector<double> gaps;
    auto add = [&gaps](double gap) {
        if (gap > 1e-12) gaps.push_back(gap);
    };
    for (std::size_t a = 0; a < constants.size(); ++a) {
        for (std::size_t b = a + 1; b < constants.size(); ++b) add(std::abs(constants[a] - constants[b]));
        for (double end : ends) add(std::abs(constants[a] - end));
    }
    return gaps;
}

}  // namespace pide::solver::detail
