// pide/plot/grid_field.hpp - a scalar field sampled on a rectangular grid.
//
// values is row-major with the horizontal index outermost:
//   values[h * vertical.size() + v] = field(horizontal[h], vertical[v])
// (for u(x,t) stored as rows of time: horizontal = t, vertical = x).
// Node coordinates must be strictly increasing.
#pragma once

#include <cstddef>
#include <vector>

namespace pide::plot {

struct GridField {
    std::vector<double> horizontal;
    std::vector<double> vertical;
    std::vector<double> values;

    double at(std::size_t h, std::size_t v) const { return values[h * vertical.size() + v]; }
    /// Throws std::invalid_argument when sizes do not match or nodes are not increasing.
    void validate() const;
    /// Every `stride`-th node (the last one always kept) so that at most `max_h` x `max_v` remain.
    GridField thinned(std::size_t max_h, std::size_t max_v) const;
};

/// Edges of the cells centred on the nodes: midpoints, half a spacing beyond the ends.
std::vector<double> cell_edges(const std::vector<double>& nodes);

}  // namespace pide::plot
