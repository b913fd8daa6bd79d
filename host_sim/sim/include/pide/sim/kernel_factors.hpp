// pide/sim/kernel_factors.hpp - f on the plant grid where the plant uses it (y >= x).
//
//     dense:     KernelTriangle, row i holds f(x_i, x_j) for j = i..N, packed by rows
//                (pide/solver/packed_triangle.hpp): values[row_offset(i) + (j - i)]
//     low rank:  f(x_i, x_j) ~ sum_{r < rank} a[r (N+1) + i] b[r (N+1) + j]   (j >= i)
//
// The factors come from cross approximation on evaluations of f, never an
// (N+1)^2 array (the solver's pide::solver::CrossBuilder): crosses proposed by
// partial pivoting (the residual at x_i, its largest entry y_j, the residual at
// y_j, while the pivot exceeds tol max |f| over the samples taken), then every
// node of the triangle is checked and the cross through the largest residual is
// added, until the residual is at most tol max |f| over the triangle. A cross
// reads whole grid rows and columns; where f is not finite there (below the
// diagonal too) there are no factors, and the plant uses the triangle.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "pide/solver/packed_triangle.hpp"

namespace pide::sim {

using KernelFunction = std::function<double(double, double)>;

struct KernelTriangle {
    std::size_t grid = 0;
    std::vector<double> values;  ///< (N+1)(N+2)/2 samples, rows as above

    /// row(i)[k] = f(x_i, x_{i+k}), k = 0..N-i.
    const double* row(std::size_t i) const { return values.data() + pide::solver::PackedTriangle{grid}.row_offset(i); }
};

struct KernelFactors {
    std::size_t rank = 0;
    std::vector<double> a;  ///< rank x (N+1), row-major
    std::vector<double> b;  ///< rank x (N+1), row-major
};

/// Samples of f on the triangle y >= x; throws std::invalid_argument naming the node where f is not finite.
KernelTriangle sample_kernel_triangle(const KernelFunction& f, std::size_t grid);

/// Low-rank factors with residual at most tol max |f| on the triangle, or nothing
/// (rank above pide::solver::kMaxLowRank, or f not finite on a row or column a cross needs).
std::optional<KernelFactors> factor_kernel(const KernelFunction& f, std::size_t grid, double tol = 1e-12);

}  // namespace pide::sim
