// pide/solver/low_rank.hpp - separable approximation of the plant kernel f.
//
//     f(x_i, y_j) ~ sum_{r < rank} a[r][i] b[r][j],   x_i = y_i = i/N, i, j = 0..N
//
// found by cross approximation with full pivoting on the (N+1) x (N+1) samples:
// pick the largest residual entry, subtract the rank-one cross through it,
// stop when every residual entry is at most relative_tolerance * max |f|.
// With it the Volterra integrals of the kernel equations become running sums.
//
// cross_approximation() finds the same kind of factors from a few rows and
// columns of f, never sampling the whole square: each cross goes through a
// rook pivot (an entry largest in its residual row and its residual column,
// found by alternating row and column searches from a start row), the next
// search starts at the largest entry of the last column outside the rows used.
// When the pivot falls to relative_tolerance * (largest |f| seen), the residual
// is checked on a lattice of about 65 x 65 nodes (every node for small grids,
// always including x, y = 0 and 1); a lattice entry above the threshold starts
// the next cross. relative_error is the largest residual seen on the lattice,
// relative to the largest |f| seen: an estimate (not a bound) of the error on
// the whole grid, exact on it when the lattice is the grid.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace pide::solver {

/// Largest rank of low_rank_factor() (the observer's separable paths); the
/// kernel solver's cross approximation allows kMaxCrossRank (at least this
/// many on every grid).
inline constexpr std::size_t kMaxLowRank = 8;

/// Largest rank of cross_approximation() (the kernel solver's separable path).
inline constexpr std::size_t kMaxCrossRank = 32;

struct LowRank {
    std::size_t rank = 0;
    double relative_error = 0.0;         ///< max |f - sum a b| / max |f| on the nodes checked
    std::vector<std::vector<double>> a;  ///< rank rows of N+1 values, a[r][i] at x_i
    std::vector<std::vector<double>> b;  ///< rank rows of N+1 values, b[r][j] at y_j
};

/// Samples f on the (grid+1)^2 nodes and factors them; nullopt when the rank
/// needed for relative_tolerance exceeds kMaxLowRank.
std::optional<LowRank> low_rank_factor(const std::function<double(double, double)>& f, std::size_t grid,
                                       double relative_tolerance);

/// Cross approximation of f on the (grid+1)^2 nodes from rows, columns and the
/// check lattice only; nullopt when a sample is not finite or the rank needed
/// exceeds max_rank.
std::optional<LowRank> cross_approximation(const std::function<double(double, double)>& f, std::size_t grid,
                                           double relative_tolerance, std::size_t max_rank = kMaxCrossRank);

/// The same on samples already taken: samples_by_y[j * (grid+1) + i] = f(x_i, y_j).
std::optional<LowRank> low_rank_factor_samples(const std::vector<double>& samples_by_y, std::size_t grid,
                                               double relative_tolerance);

}  // namespace pide::solver
