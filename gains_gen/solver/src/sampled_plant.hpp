// The plant sampled on the solver grid, and the trapezoid Volterra integral
// of a row swept upward in y.
//
//     c_nodes[i]                = c(x_i)
//     f_by_y[j*(N+1) + i]       = f(x_i, y_j)      (row j: the integrand of node j, contiguous in i)
//
//     RowIntegral over v_lo..v_j (trapezoid, h = 1/N):
//       \int_{y_lo}^{y_j} v(th) f(th, y_j) dth = explicit_part(j) + diagonal(j) v_j
//       explicit_part(j) = h [v_lo f(lo,j)/2 + sum_{lo<m<j} v_m f(m,j)]   (0 for j = lo)
//       diagonal(j)      = h f(j,j)/2                                     (0 for j = lo)
//     Dense: a contiguous dot product per node. Separable f = sum_r a_r b_r:
//       explicit_part(j) = sum_r b_r(j) Q_r,  Q_r the running sum of h w_m v_m a_r(m),
//       updated by commit(j, v_j) in O(rank).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "pide/kernels/low_rank.hpp"
#include "pide/kernels/plant.hpp"
#include "pide/kernels/solve.hpp"

namespace pide::kernels::detail {

struct SampledPlant {
    std::size_t grid = 0;   ///< N
    double step = 0.0;      ///< h = 1/N
    std::vector<double> c_nodes;
    std::vector<double> f_by_y;  ///< empty on the separable path
    std::optional<LowRank> low_rank;
    std::vector<double> f_diagonal;  ///< f(x_j, y_j) (or its separable value), j = 0..N

    std::size_t rank() const { return low_rank ? low_rank->rank : 0; }
};

SampledPlant sample_plant(const Plant& plant, std::size_t grid, const SolveOptions& options);

/// Contiguous dot product sum_{m < count} a[m] b[m].
double dot(const double* a, const double* b, std::size_t count);

class RowIntegral {
public:
    /// `row` holds v_m at row[m]; it is read on the dense path only.
    RowIntegral(const SampledPlant& plant, const double* row, std::size_t lo);

    double explicit_part(std::size_t j) const;
    double diagonal(std::size_t j) const { return j == lo_ ? 0.0 : 0.5 * plant_.step * plant_.f_diagonal[j]; }
    /// Records v_j (call for j = lo, lo+1, ... in order).
    void commit(std::size_t j, double value);

private:
    const SampledPlant& plant_;
    const double* row_;
    std::size_t lo_;
    std::array<double, kMaxLowRank> running_{};
};

}  // namespace pide::kernels::detail
