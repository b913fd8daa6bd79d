// Cubic interpolation that does not reach across kinks (ENO stencil choice),
// for evaluating the solved 1-D tables at arbitrary points and for the feet
// of the J march's partial step.
//
//     v(at) ~ sum_k weight[k] v[node[k]]
//
// For `at` in [x_i, x_{i+1}] the candidate stencils are the four-node windows
// containing that interval, {i-2..i+1}, {i-1..i+2}, {i..i+3} (inside the node
// range); the one with the smallest |third divided difference| is used. On
// smooth data every candidate is fourth order; next to a kink that sits on a
// node (where the solver's characteristics put them) the window on the smooth
// side is chosen, so the kink is not smeared over two cells. Exact at nodes.
//
// Kinks at known positions (kink_lines.hpp) split the nodes into smooth
// pieces; a node within kKinkSlack cells of a kink belongs to both sides. The
// windows are restricted to `at`'s piece, the one nearest to `at` extrapolating
// into the part of a cell beyond the piece's last node. A piece with fewer than
// four nodes (two kinks, or a kink and an end, less than three cells apart)
// adds the values at its kinks, each extrapolated from the piece beyond it (v
// is continuous), and interpolates the four points nearest to `at`: third
// order in the piece's width instead of a constant.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "kink_lines.hpp"
#include "pide/quadrature.hpp"

namespace pide::solver::detail {

struct Weights {
    std::array<std::size_t, 12> node{};
    std::array<double, 12> weight{};
    std::size_t count = 0;

    void add(std::size_t at, double w) {
        node[count] = at;
        weight[count] = w;
        ++count;
    }
    double apply(const double* values) const {
        double sum = 0.0;
        for (std::size_t k = 0; k < count; ++k) sum += weight[k] * values[node[k]];
        return sum;
    }
};

/// The nodes lo..hi (count of them, 0 = none) between the kinks `left` and `right`.
struct Piece {
    std::size_t lo = 0;
    std::size_t hi = 0;
    std::size_t count = 0;
    bool has_left = false;
    bool has_right = false;
    double left = 0.0;
    double right = 0.0;
};

/// The piece of `at`; a kink equal to `at` bounds it from below, or from above when `below`.
template <class Kinks>
Piece piece_at(const std::vector<double>& nodes, double at, const Kinks& kinks, bool below = false) {
    const std::size_t size = nodes.size();
    const double slack = kKinkSlack * (nodes.back() - nodes.front()) / static_cast<double>(size - 1);
    Piece piece;
    std::size_t lo = 0;
    std::size_t end = size;  // one past hi
    for (double kink : kinks) {
        if (kink < at || (kink == at && !below)) {
            lo = std::max(lo, static_cast<std::size_t>(std::lower_bound(nodes.begin(), nodes.end(), kink - slack) -
                                                       nodes.begin()));
            piece.has_left = true;
            piece.left = kink;
        } else {
            end = std::min(end, static_cast<std::size_t>(std::upper_bound(nodes.begin(), nodes.end(), kink + slack) -
                                                         nodes.begin()));
            if (!piece.has_right) {
                piece.has_right = true;
                piece.right = kink;
            }
        }
    }
    piece.lo = lo;
    piece.count = end > lo ? end - lo : 0;
    piece.hi = piece.count > 0 ? end - 1 : lo;
    return piece;
}

/// Lagrange weights of the points `at_point` (count <= 4) at `at`.
inline void lagrange_weights(const double* at_point, std::size_t count, double at, double* weight) {
    for (std::size_t k = 0; k < count; ++k) weight[k] = pide::quadrature::lagrange_value(at_point, count, k, at);
}

/// ENO cubic within the piece's nodes (>= 4), or Lagrange through all of them (1..3).
inline Weights piece_weights(const std::vector<double>& nodes, const double* values, const Piece& piece, double at) {
    Weights result;
    if (piece.count < 4) {
        double w[4];
        lagrange_weights(nodes.data() + piece.lo, piece.count, at, w);
        for (std::size_t k = 0; k < piece.count; ++k) result.add(piece.lo + k, w[k]);
        return result;
    }
    const auto above = static_cast<std::size_t>(std::upper_bound(nodes.begin(), nodes.end(), at) - nodes.begin());
    const std::size_t interval =
        std::clamp<std::size_t>(above == 0 ? 0 : above - 1, 0, nodes.size() - 2);  // [x_i, x_{i+1}]
    std::size_t lowest = std::max(interval >= 2 ? interval - 2 : 0, piece.lo);
    std::size_t highest = std::min(interval, piece.hi - 3);
    if (lowest > highest) {
        // `at` is beyond the piece's last (or before its first) node: the window at that end.
        lowest = std::clamp(interval >= 1 ? interval - 1 : 0, piece.lo, piece.hi - 3);
        highest = lowest;
    }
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
    double w[4];
    lagrange_weights(nodes.data() + best_first, 4, at, w);
    for (std::size_t k = 0; k < 4; ++k) result.add(best_first + k, w[k]);
    return result;
}

/// nodes sorted ascending (size >= 1), values[k] at nodes[k], kinks ascending.
template <class Kinks>
Weights kinked_weights(const std::vector<double>& nodes, const double* values, double at, const Kinks& kinks) {
    const std::size_t size = nodes.size();
    if (size < 4) return piece_weights(nodes, values, Piece{0, size - 1, size}, at);
    const Piece piece = piece_at(nodes, at, kinks);
    if (piece.count >= 4) return piece_weights(nodes, values, piece, at);

    // A narrow piece: its nodes and the values at its kinks, extrapolated from beyond.
    const double slack = kKinkSlack * (nodes.back() - nodes.front()) / static_cast<double>(size - 1);
    struct Point {
        double at;
        Weights weights;
    };
    std::array<Point, 6> points{};
    std::size_t count = 0;
    auto add_ghost = [&](double kink, bool from_below) {
        const Piece beyond = piece_at(nodes, kink, kinks, from_below);
        if (beyond.count > 0) points[count++] = Point{kink, piece_weights(nodes, values, beyond, kink)};
    };
    if (piece.has_left && (piece.count == 0 || nodes[piece.lo] - piece.left > slack)) add_ghost(piece.left, true);
    for (std::size_t k = 0; k < piece.count; ++k) {
        Weights node_weight;
        node_weight.add(piece.lo + k, 1.0);
        points[count++] = Point{nodes[piece.lo + k], node_weight};
    }
    if (piece.has_right && (piece.count == 0 || piece.right - nodes[piece.hi] > slack)) add_ghost(piece.right, false);
    if (count == 0) return piece_weights(nodes, values, piece_at(nodes, at, std::array<double, 0>{}), at);

    std::size_t first = 0;
    std::size_t last = count;  // the four points nearest to `at`
    while (last - first > 4) {
        if (std::abs(points[first].at - at) > std::abs(points[last - 1].at - at))
            ++first;
        else
            --last;
    }
    double position[4];
    double w[4];
    for (std::size_t k = first; k < last; ++k) position[k - first] = points[k].at;
    lagrange_weights(position, last - first, at, w);
    Weights result;
    for (std::size_t k = first; k < last; ++k)
        for (std::size_t m = 0; m < points[k].weights.count; ++m)
            result.add(points[k].weights.node[m], w[k - first] * points[k].weights.weight[m]);
    return result;
}

template <class Kinks>
double interpolate_eno(const std::vector<double>& nodes, const std::vector<double>& values, double at,
                       const Kinks& kinks) {
    return kinked_weights(nodes, values.data(), at, kinks).apply(values.data());
}

inline double interpolate_eno(const std::vector<double>& nodes, const std::vector<double>& values, double at) {
    return interpolate_eno(nodes, values, at, std::array<double, 0>{});
}

}  // namespace pide::solver::detail
