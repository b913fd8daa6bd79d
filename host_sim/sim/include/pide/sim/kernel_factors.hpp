// pide/sim/kernel_factors.hpp - f sampled on the plant grid, dense or as a low-rank sum.
//
//     f(x_i, x_j) ~ sum_{r < rank} a[r (N+1) + i] b[r (N+1) + j],   x_i = i/N
//
// found by the solver's cross approximation (pide::kernels::low_rank_factor_samples),
// accepted when the largest residual is below tol times the largest |f|.
// With it the plant's integral term costs O(rank N) per step instead of O(N^2).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace pide::sim {

struct KernelFactors {
    std::size_t rank = 0;
    std::vector<double> a;  ///< rank x (N+1), row-major
    std::vector<double> b;  ///< rank x (N+1), row-major
};

/// Row-major (N+1) x (N+1) samples f(x_i, x_j).
std::vector<double> sample_kernel(const std::function<double(double, double)>& f, std::size_t grid);

/// Low-rank factors of the samples, or nothing when rank pide::kernels::kMaxLowRank does not reach tol.
std::optional<KernelFactors> factor_kernel(const std::vector<double>& samples, std::size_t grid,
                                           double tol = 1e-12);

}  // namespace pide::sim
