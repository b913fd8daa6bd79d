// pide/solver/observer_gain.hpp - the output-injection gain of the outlet observer.
//
// The observer driven by y(t) = u(1,t) alone,
//
//     uh_t = -uh_x + c(x) y(t-D2) + \int_x^1 f(x,y) uh(y,t) dy + p(x) (y(t) - uh(1,t)),   uh(0,t) = U(t-D1),
//
// has the error dynamics e_t = -e_x + \int_x^1 f e dy - p(x) e(1,t), e(0,t) = 0, which the
// transformation e(x) = w(x) - \int_x^1 P(x,y) w(y) dy maps onto w_t = -w_x, w(0,t) = 0
// (zero for t >= 1) when, on the triangle 0 <= x <= y <= 1,
//
//     P_x + P_y = -f(x,y) + \int_x^y f(x,th) P(th,y) dth,    P(0,y) = 0,    p(x) = -P(x,1).
//
// March (h = 1/N, P_{i,j} = P(x_i, y_j)): every node lies on the characteristic (x+s, y+s)
// from (0, y-x), and the integral needs the same level y_j at th > x only. Levels j = 0..N
// upward; within a level i from j down to 1, the trapezoid rule along the characteristic
//
//     P_{i,j} = P_{i-1,j-1} + (h/2) [S_{i-1,j-1} + S_{i,j}],   S = -f + \int_x^y f(x,th) P(th,y) dth,
//
// with the trapezoid rule in th, implicit in P_{i,j} only through its own weight h f_ii/2
// (a scalar factor 1/(1 - h^2 f_ii/4)); P_{0,j} = 0 and S_{0,j} is kept for the next level.
// Second order. Cost O(N^3/6) multiply-adds on the dense path (contiguous dot products
// along th); when f = sum_r a_r(x) b_r(y) (pide/solver/low_rank.hpp) the th-integral
// of a level is a running sum from th = y down, O(r N^2).
//
// Storage, packed by level (the integral reads a level contiguously in th):
//
//     table[j (j+1)/2 + i] = P(x_i, y_j),   0 <= i <= j <= N      (PackedTriangle by columns)
//
// The last level (j = N) is -p at the nodes. The gain keeps a copy of the plant it was
// solved for: the discrete observer (pide/solver/outlet_fir.hpp) needs c and f as well.
#pragma once

#include <cstddef>
#include <vector>

#include "pide/solver/packed_triangle.hpp"
#include "pide/solver/plant.hpp"

namespace pide::solver {

class ObserverGain {
public:
    ObserverGain(Plant plant, std::size_t grid, std::size_t rank, std::vector<double> table);

    const Plant& plant() const { return plant_; }
    std::size_t grid() const { return grid_; }
    /// Rank of the separable f used by the solve; 0 = general (dense) path.
    std::size_t rank() const { return rank_; }

    /// P(x_i, y_j), i <= j.
    double kernel_node(std::size_t i, std::size_t j) const {
        return table_[PackedTriangle{grid_}.column_offset(j) + i];
    }
    /// p(x_i) = -P(x_i, 1), i = 0..N.
    double injection_node(std::size_t i) const { return -kernel_node(i, grid_); }
    /// p(x) by cubic Lagrange interpolation on the nodes (exact on nodes), x in [0, 1].
    double injection(double x) const;
    /// P(x, y), 0 <= x <= y <= 1, linear on the triangles of the grid (each cell split along
    /// its diagonal, so that the diagonal cells use nodes with i <= j only); exact on nodes.
    double kernel(double x, double y) const;
    /// max |p| over the nodes.
    double max_abs_injection() const;
    /// False when any stored value is NaN or infinite.
    bool all_finite() const;

private:
    Plant plant_;
    std::size_t grid_;
    std::size_t rank_;
    std::vector<double> table_;
};

struct ObserverGainOptions {
    bool allow_low_rank = true;         ///< use the separable path when f factors to low_rank_tolerance
    double low_rank_tolerance = 1e-12;  ///< relative to max |f| on the grid nodes
};

/// Solves on N = grid intervals (c and the delays are not used, only kept). Throws
/// std::invalid_argument for grid < 2 or a plant without f.
ObserverGain solve_observer_gain(const Plant& plant, std::size_t grid, const ObserverGainOptions& options = {});

}  // namespace pide::solver
