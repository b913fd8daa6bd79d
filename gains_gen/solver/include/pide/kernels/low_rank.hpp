// pide/kernels/low_rank.hpp - separable approximation of the plant kernel f.
//
//     f(x_i, y_j) ~ sum_{r < rank} a[r][i] b[r][j],   x_i = y_i = i/N, i, j = 0..N
//
// found by cross approximation with full pivoting on the (N+1) x (N+1) samples:
// pick the largest residual entry, subtract the rank-one cross through it,
// stop when every residual entry is at most relative_tolerance * max |f|.
// With it the Volterra integrals of the kernel equations become running sums.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace pide::kernels {

/// Largest rank the solver accepts as "low rank".
inline constexpr std::size_t kMaxLowRank = 8;

struct LowRank {
    std::size_t rank = 0;
    std::vector<std::vector<double>> a;  ///< rank rows of N+1 values, a[r][i] at x_i
    std::vector<std::vector<double>> b;  ///< rank rows of N+1 values, b[r][j] at y_j
};

/// Samples f on the (grid+1)^2 nodes and factors them; nullopt when the rank
/// needed for relative_tolerance exceeds kMaxLowRank.
std::optional<LowRank> low_rank_factor(const std::function<double(double, double)>& f, std::size_t grid,
                                       double relative_tolerance);

/// The same on samples already taken: samples_by_y[j * (grid+1) + i] = f(x_i, y_j).
std::optional<LowRank> low_rank_factor_samples(const std::vector<double>& samples_by_y, std::size_t grid,
                                               double relative_tolerance);

}  // namespace pide::kernels
