#include "pide/sim/kernel_factors.hpp"

#include "pide/kernels/low_rank.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pide::sim {

std::vector<double> sample_kernel(const std::function<double(double, double)>& f, std::size_t grid) {
    const std::size_t n = grid + 1;
    std::vector<double> samples(n * n);
    for (std::size_t i = 0; i < n; ++i) {
        const double x = static_cast<double>(i) / static_cast<double>(grid);
        for (std::size_t j = 0; j < n; ++j) {
            const double y = static_cast<double>(j) / static_cast<double>(grid);
            const double value = f(x, y);
            if (!std::isfinite(value))
                throw std::invalid_argument("plant kernel f is not finite at x = " + std::to_string(x) +
                                            ", y = " + std::to_string(y));
            samples[i * n + j] = value;
        }
    }
    return samples;
}

std::optional<KernelFactors> factor_kernel(const std::vector<double>& samples, std::size_t grid, double tol) {
    const std::size_t n = grid + 1;
    if (samples.size() != n * n) throw std::invalid_argument("factor_kernel: sample count does not match grid");
    std::vector<double> by_y(n * n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) by_y[j * n + i] = samples[i * n + j];
    const std::optional<pide::kernels::LowRank> low_rank = pide::kernels::low_rank_factor_samples(by_y, grid, tol);
    if (!low_rank) return std::nullopt;
    KernelFactors factors;
    factors.rank = low_rank->rank;
    for (std::size_t r = 0; r < low_rank->rank; ++r) {
        factors.a.insert(factors.a.end(), low_rank->a[r].begin(), low_rank->a[r].end());
        factors.b.insert(factors.b.end(), low_rank->b[r].begin(), low_rank->b[r].end());
    }
    return factors;
}

}  // namespace pide::sim
