// Cubic interpolation that does not reach across kinks (ENO stencil choice),
// for evaluating the solved 1-D tables at arbitrary points.
//
// For `at` in [x_i, x_{i+1}] the candidate stencils are the four-node windows
// containing that interval, {i-2..i+1}, {i-1..i+2}, {i..i+3} (inside the node
// range); the one with the smallest |third divided difference| is used. On
// smooth data every candidate is fourth order; next to a kink that sits on a
// node (where the solver's characteristics put them) the window on the smooth
// side is chosen, so the kink is not smeared over two cells. Exact at nodes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "pide/quadrature.hpp"

namespace pide::kernels::detail {

/// sum_k L_k(at) values[first + k] on the nodes first .. first+count-1.
inline double lagrange_window(const std::vector<double>& nodes, const std::vector<double>& values,
                              std::size_t first, std::size_t count, double at) {
    double sum = 0.0;
    for (std::size_t k = 0; k < count; ++k)
        sum += pide::quadrature::lagrange_value(nodes.data() + first, count, k, at) * values[first + k];
    return sum;
}

/// nodes sorted ascending, values[k] at nodes[k], nodes.size() >= 1.
inline double interpolate_eno(const std::vector<double>& nodes, const std::vector<double>& values, double at) {
    const std::size_t size = nodes.size();
    const std::size_t count = std::min<std::size_t>(4, size);
    if (count < 4) return lagrange_window(nodes, values, 0, count, at);
    const auto above = static_cast<std::size_t>(std::upper_bound(nodes.begin(), nodes.end(), at) - nodes.begin());
    const std::size_t interval = std::clamp<std::size_t>(above == 0 ? 0 : above - 1, 0, size - 2);  // [x_i, x_{i+1}]
    const std::size_t lowest = interval >= 2 ? interval - 2 : 0;
    const std::size_t highest = std::min(interval, size - 4);

    std::size_t best_first = std::clamp(interval >= 1 ? interval - 1 : 0, lowest, highest);
    double best_difference = -1.0;
    for (std::size_t first = lowest; first <= highest; ++first) {
        double difference = 0.0;  // third divided difference over nodes first..first+3
        for (std::size_t k = first; k < first + 4; ++k) {
            double denominator = 1.0;
            for (std::size_t m = first; m < first + 4; ++m)
                if (m != k) denominator *= nodes[k] - nodes[m];
            difference += values[k] / denominator;
        }
        difference = std::abs(difference);
        if (best_difference < 0.0 || difference < best_difference) {
            best_difference = difference;
            best_first = first;
        }
    }
    return lagrange_window(nodes, values, best_first, 4, at);
}

}  // namespace pide::kernels::detail
