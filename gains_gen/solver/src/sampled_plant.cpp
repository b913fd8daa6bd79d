#include "sampled_plant.hpp"

#include <stdexcept>

namespace pide::kernels::detail {

SampledPlant sample_plant(const Plant& plant, std::size_t grid, const SolveOptions& options) {
    if (!plant.c || !plant.f) throw std::invalid_argument("pide::kernels: plant needs both c and f");
    SampledPlant sampled;
    sampled.grid = grid;
    sampled.step = 1.0 / static_cast<double>(grid);
    const std::size_t nodes = grid + 1;
    sampled.c_nodes.resize(nodes);
    for (std::size_t i = 0; i < nodes; ++i) sampled.c_nodes[i] = plant.c(static_cast<double>(i) * sampled.step);

    std::vector<double> f_by_y(nodes * nodes);
    for (std::size_t j = 0; j < nodes; ++j) {
        const double y = static_cast<double>(j) * sampled.step;
        for (std::size_t i = 0; i < nodes; ++i) f_by_y[j * nodes + i] = plant.f(static_cast<double>(i) * sampled.step, y);
    }
    if (options.allow_low_rank) sampled.low_rank = low_rank_factor_samples(f_by_y, grid, options.low_rank_tolerance);

    sampled.f_diagonal.resize(nodes);
    if (sampled.low_rank) {
        const LowRank& factors = *sampled.low_rank;
        for (std::size_t j = 0; j < nodes; ++j) {
            double value = 0.0;
            for (std::size_t r = 0; r < factors.rank; ++r) value += factors.a[r][j] * factors.b[r][j];
            sampled.f_diagonal[j] = value;
        }
        sampled.spare = std::move(f_by_y);
    } else {
        for (std::size_t j = 0; j < nodes; ++j) sampled.f_diagonal[j] = f_by_y[j * nodes + j];
        sampled.f_by_y = std::move(f_by_y);
    }
    sampled.implicit_inverse.resize(nodes);
    for (std::size_t j = 0; j < nodes; ++j)
        sampled.implicit_inverse[j] = 1.0 / (1.0 - 0.25 * sampled.step * sampled.step * sampled.f_diagonal[j]);
    return sampled;
}

double dot(const double* a, const double* b, std::size_t count) {
    double sum = 0.0;
#pragma omp simd reduction(+ : sum)
    for (std::size_t m = 0; m < count; ++m) sum += a[m] * b[m];
    return sum;
}

}  // namespace pide::kernels::detail
