#include "pide/kernels/low_rank.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace pide::kernels {

std::optional<LowRank> low_rank_factor_samples(const std::vector<double>& samples_by_y, std::size_t grid,
                                               double relative_tolerance) {
    const std::size_t nodes = grid + 1;
    if (samples_by_y.size() != nodes * nodes)
        throw std::invalid_argument("pide::kernels::low_rank_factor_samples: expected (grid+1)^2 samples");
    double largest = 0.0;
    for (double v : samples_by_y) {
        if (!std::isfinite(v)) return std::nullopt;
        largest = std::max(largest, std::abs(v));
    }
    const double threshold = relative_tolerance * largest;

    // The residual is never stored: row j is samples row j minus sum_r b_r(j) a_r.
    LowRank factors;
    std::vector<double> residual_row(nodes);
    auto load_residual_row = [&](std::size_t j) {
        std::copy_n(samples_by_y.begin() + static_cast<std::ptrdiff_t>(j * nodes), nodes, residual_row.begin());
        for (std::size_t r = 0; r < factors.rank; ++r) {
            const double scale = factors.b[r][j];
            const double* a = factors.a[r].data();
#pragma omp simd
            for (std::size_t i = 0; i < nodes; ++i) residual_row[i] -= scale * a[i];
        }
    };
    for (;;) {
        std::size_t pivot_x = 0, pivot_y = 0;
        double pivot_abs = 0.0;
        for (std::size_t j = 0; j < nodes; ++j) {
            load_residual_row(j);
            for (std::size_t i = 0; i < nodes; ++i) {
                const double magnitude = std::abs(residual_row[i]);
                if (magnitude > pivot_abs) {
                    pivot_abs = magnitude;
                    pivot_x = i;
                    pivot_y = j;
                }
            }
        }
        if (pivot_abs <= threshold) break;
        if (factors.rank == kMaxLowRank) return std::nullopt;
        load_residual_row(pivot_y);
        const double pivot_value = residual_row[pivot_x];
        std::vector<double> b(nodes);
        for (std::size_t j = 0; j < nodes; ++j) {
            double value = samples_by_y[j * nodes + pivot_x];
            for (std::size_t r = 0; r < factors.rank; ++r) value -= factors.b[r][j] * factors.a[r][pivot_x];
            b[j] = value / pivot_value;
        }
        factors.a.push_back(residual_row);
        factors.b.push_back(std::move(b));
        ++factors.rank;
    }
    return factors;
}

std::optional<LowRank> low_rank_factor(const std::function<double(double, double)>& f, std::size_t grid,
                                       double relative_tolerance) {
    if (grid < 1) throw std::invalid_argument("pide::kernels::low_rank_factor: grid must be >= 1");
    const std::size_t nodes = grid + 1;
    const double step = 1.0 / static_cast<double>(grid);
    std::vector<double> samples(nodes * nodes);
    for (std::size_t j = 0; j < nodes; ++j)
        for (std::size_t i = 0; i < nodes; ++i)
            samples[j * nodes + i] = f(static_cast<double>(i) * step, static_cast<double>(j) * step);
    return low_rank_factor_samples(samples, grid, relative_tolerance);
}

}  // namespace pide::kernels
