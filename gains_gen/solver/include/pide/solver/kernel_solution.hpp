// pide/solver/kernel_solution.hpp - the solved kernels K, F, J, G on a grid of N intervals.
//
// Storage (h = 1/N, tables row-major; J (N+1) x (N+1), K its upper triangle):
//
//     k_table[o(i) + j - i] = K(x_i, y_j)  for j >= i, packed rows, o(i) = i(N+1) - i(i-1)/2
//     j_table[n*(N+1) + j] = J(s_n, y_j)   s_n = n h, y_j = j h (rows 0 and N exact, the
//                                          others interpolated in s between march levels)
//     f_boundary[i]        = Fb(x_i) = F(x_i, 0)
//     level_s[k]           = s of the J march levels: k h/D1, k = 0..floor(N D1), then 1
//     j0_levels[k]         = J(level_s[k], 0),   gamma_levels[k] = Gam(level_s[k]) = G(level_s[k], 0)
//
// F and G are not stored as surfaces; they follow from their characteristics
// (docs/numerics.md section 3, r = D1/D2):
//
//     F(x,y) = Fb(x + D2 y)  if x + D2 y <= 1,   else 0
//     G(s,y) = F(0, y - r s) if y >= r s,        else Gam(s - y/r)
//
// One-dimensional evaluations (j1 on the y nodes, j0 and Gam on the level
// nodes) interpolate with a cubic through four nodes around the point,
// choosing among the windows that contain the interval the smoothest one
// (smallest third divided difference): fourth order on smooth stretches,
// exact on nodes, and a kink on a node (the corner characteristic of J reaches
// y = 0 exactly at level s = 1/D1) is not smeared. J has kinks along
// y + D1 s = c, c in {1, D2, 1 + D2} (src/kink_lines.hpp): J(1,.) at y = c - D1 and
// J(.,0) at s = c/D1; where one falls inside a cell (N D1 or N D2 not whole) the
// windows are restricted to the nodes on the point's side of it. Fb uses the centred window
// of the K march's inflow, so K(x,1) = F(x,1)/D2 holds to rounding. G keeps its two branches
// apart, so its kink at y = r s is not smeared either. The surfaces k()
// and j() interpolate linearly on triangles (for plotting). A solve without
// surfaces (SolveOptions::surfaces = false) keeps only K(0, .) and J(1, .)
// (k_table and j_table of N+1 values): the tables, not k(), j(), k_node(), j_node().
#pragma once

#include <cstddef>
#include <vector>

namespace pide::solver {

/// What the two marches leave (storage above), handed to KernelSolution as a whole.
struct MarchedKernels {
    std::size_t grid = 0;  ///< N
    double input_delay_s = 0.0;
    double state_delay_s = 0.0;
    std::size_t rank = 0;              ///< of the separable f used; 0 = general (dense) path
    double approximation_error = 0.0;  ///< of that separable f (cross approximation); 0 on the general path
    std::vector<double> k_table;
    std::vector<double> j_table;
    std::vector<double> f_boundary;
    std::vector<double> level_s;
    std::vector<double> j0_levels;
    std::vector<double> gamma_levels;
};

class KernelSolution {
public:
    explicit KernelSolution(MarchedKernels kernels);

    std::size_t grid() const { return kernels_.grid; }
    double input_delay_s() const { return kernels_.input_delay_s; }
    double state_delay_s() const { return kernels_.state_delay_s; }
    /// Rank of the separable f used by the solve; 0 = general (dense) path.
    std::size_t rank() const { return kernels_.rank; }
    /// max |f - separable f| / max |f| on the nodes the cross approximation checked; 0 on the general path.
    double approximation_error() const { return kernels_.approximation_error; }

    double k(double x, double y) const;         ///< K on 0 <= x <= y <= 1
    double f_kernel(double x, double y) const;  ///< F on [0,1]^2
    double j(double s, double y) const;         ///< J on [0,1]^2
    double g(double s, double y) const;         ///< G on [0,1]^2, from its characteristics
    double j1(double y) const;                  ///< J(1, y)
    double j0(double s) const;                  ///< J(s, 0)
    double g1(double y) const;                  ///< G(1, y)
    double f_boundary(double x) const;          ///< Fb(x) = F(x, 0); 0 for x > 1
    double gamma(double s) const;               ///< Gam(s) = G(s, 0)

    /// False after a solve without surfaces: k(), j(), k_node() and j_node() throw std::logic_error.
    bool has_surfaces() const { return kernels_.j_table.size() > kernels_.grid + 1; }
    double k_node(std::size_t i, std::size_t j) const;  ///< K(x_i, y_j), j >= i
    double j_node(std::size_t n, std::size_t j) const;

    /// The J march levels in s and J, Gam there (see the storage above).
    const std::vector<double>& level_s() const { return kernels_.level_s; }
    const std::vector<double>& j0_levels() const { return kernels_.j0_levels; }
    const std::vector<double>& gamma_levels() const { return kernels_.gamma_levels; }

    /// Largest |value| over the nodes of J(1,.), J(.,0) (levels) and G(1,.) (y nodes).
    double max_abs() const { return max_abs_; }
    /// False when any stored kernel value is NaN or infinite.
    bool all_finite() const;

private:
    MarchedKernels kernels_;
    std::vector<double> j1_kinks_;  ///< kinks of J(1, .) inside (0, 1), the y = c - D1 of kink_lines.hpp
    std::vector<double> j0_kinks_;  ///< kinks of J(., 0) inside (0, 1), the s = c/D1
    std::vector<double> y_nodes_;   ///< i/N, i = 0..N
    std::vector<double> j1_row_;    ///< J(1, y_i), copy of the last table row
    double max_abs_ = 0.0;
};

}  // namespace pide::solver
