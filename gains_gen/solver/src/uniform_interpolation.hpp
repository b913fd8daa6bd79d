// Cubic Lagrange interpolation on a uniform grid, in units of cells.
//
//     v(t) ~ sum_{k < count} weight[k] v[first + k],   count = min(4, hi - lo + 1)
//
// The stencil is the four nodes floor(t)-1 .. floor(t)+2 around t, shifted to
// stay inside [lo, hi]; a t outside [lo, hi] extrapolates from the end nodes.
// At a node (t whole, not shifted) the weights are exactly 0 and 1.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "pide/quadrature.hpp"

namespace pide::solver::detail {

struct Stencil {
    std::size_t first = 0;
    std::size_t count = 0;
    std::array<double, 4> weight{};
};

inline Stencil lagrange_stencil(double t, std::size_t lo, std::size_t hi) {
    Stencil stencil;
    stencil.count = std::min<std::size_t>(4, hi - lo + 1);
    const double highest_first = static_cast<double>(hi + 1 - stencil.count);
    const double first = std::clamp(std::floor(t) - 1.0, static_cast<double>(lo), highest_first);
    stencil.first = static_cast<std::size_t>(first);
    double nodes[4] = {};
    for (std::size_t k = 0; k < stencil.count; ++k) nodes[k] = first + static_cast<double>(k);
    for (std::size_t k = 0; k < stencil.count; ++k)
        stencil.weight[k] = pide::quadrature::lagrange_value(nodes, stencil.count, k, t);
    return stencil;
}

inline double apply(const Stencil& stencil, const double* values) {
    double sum = 0.0;
    for (std::size_t k = 0; k < stencil.count; ++k) sum += stencil.weight[k] * values[stencil.first + k];
    return sum;
}

inline double interpolate(const double* values, std::size_t lo, std::size_t hi, double t) {
    return apply(lagrange_stencil(t, lo, hi), values);
}

}  // namespace pide::solver::detail
