#include "pide/sim/kernel_factors.hpp"

#include <cmath>
#include <stdexcept>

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

std::optional<KernelFactors> factor_kernel(const std::vector<double>& samples, std::size_t grid, double tol,
                                           std::size_t max_rank) {
    const std::size_t n = grid + 1;
    if (samples.size() != n * n) throw std::invalid_argument("factor_kernel: sample count does not match grid");
    std::vector<double> residual = samples;
    double scale = 0.0;
    for (double v : samples) scale = std::fmax(scale, std::fabs(v));
    KernelFactors factors;
    if (scale == 0.0) return factors;
    for (std::size_t r = 0; r <= max_rank; ++r) {
        std::size_t pivot = 0;
        double largest = 0.0;
        for (std::size_t k = 0; k < n * n; ++k) {
            if (std::fabs(residual[k]) > largest) {
                largest = std::fabs(residual[k]);
                pivot = k;
            }
        }
        if (largest <= tol * scale) return factors;
        if (r == max_rank) return std::nullopt;
        const std::size_t pi = pivot / n;
        const std::size_t pj = pivot % n;
        const double pivot_value = residual[pivot];
        std::vector<double> column(n), row(n);
        for (std::size_t i = 0; i < n; ++i) column[i] = residual[i * n + pj] / pivot_value;
        for (std::size_t j = 0; j < n; ++j) row[j] = residual[pi * n + j];
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) residual[i * n + j] -= column[i] * row[j];
        factors.a.insert(factors.a.end(), column.begin(), column.end());
        factors.b.insert(factors.b.end(), row.begin(), row.end());
        ++factors.rank;
    }
    return std::nullopt;
}

}  // namespace pide::sim
