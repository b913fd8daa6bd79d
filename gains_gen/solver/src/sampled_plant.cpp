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
    } else {
        for (std::size_t j = 0; j < nodes; ++j) sampled.f_diagonal[j] = f_by_y[j * nodes + j];
        sampled.f_by_y = std::move(f_by_y);
    }
    return sampled;
}

double dot(const double* a, const double* b, std::size_t count) {
    double sum = 0.0;
#pragma omp simd reduction(+ : sum)
    for (std::size_t m = 0; m < count; ++m) sum += a[m] * b[m];
    return sum;
}

RowIntegral::RowIntegral(const SampledPlant& plant, const double* row, std::size_t lo)
    : plant_(plant), row_(row), lo_(lo) {}

double RowIntegral::explicit_part(std::size_t j) const {
    if (j == lo_) return 0.0;
    const double h = plant_.step;
    if (plant_.low_rank) {
        const LowRank& factors = *plant_.low_rank;
        double sum = 0.0;
        for (std::size_t r = 0; r < factors.rank; ++r) sum += factors.b[r][j] * running_[r];
        return sum;
    }
    const double* f_row = plant_.f_by_y.data() + j * (plant_.grid + 1);
    const double interior = dot(row_ + lo_ + 1, f_row + lo_ + 1, j - lo_ - 1);
    return h * (0.5 * row_[lo_] * f_row[lo_] + interior);
}

void RowIntegral::commit(std::size_t j, double value) {
    if (!plant_.low_rank) return;
    const LowRank& factors = *plant_.low_rank;
    const double weight = (j == lo_ ? 0.5 : 1.0) * plant_.step * value;
    for (std::size_t r = 0; r < factors.rank; ++r) running_[r] += weight * factors.a[r][j];
}

}  // namespace pide::kernels::detail
