#include "pide/solver/observer_gain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "pide/solver/low_rank.hpp"
#include "sampled_plant.hpp"
#include "uniform_interpolation.hpp"

namespace pide::solver {
namespace {

/// f on the nodes as the march sees it: dense rows f(x_i, .) contiguous in the
/// second argument, or the separable factors.
struct ObserverKernel {
    std::size_t grid = 0;
    std::vector<double> by_x;  ///< by_x[i (N+1) + m] = f(x_i, y_m); empty on the separable path
    std::optional<LowRank> low_rank;

    double at(std::size_t i, std::size_t m) const {
        if (!low_rank) return by_x[i * (grid + 1) + m];
        double value = 0.0;
        for (std::size_t r = 0; r < low_rank->rank; ++r) value += low_rank->a[r][i] * low_rank->b[r][m];
        return value;
    }
};

ObserverKernel sample_kernel(const Plant& plant, std::size_t grid, const ObserverGainOptions& options) {
    const std::size_t nodes = grid + 1;
    const double h = 1.0 / static_cast<double>(grid);
    std::vector<double> by_y(nodes * nodes);  // by_y[m (N+1) + i] = f(x_i, y_m), the layout of low_rank.hpp
    for (std::size_t m = 0; m < nodes; ++m)
        for (std::size_t i = 0; i < nodes; ++i)
            by_y[m * nodes + i] = plant.f(static_cast<double>(i) * h, static_cast<double>(m) * h);
    ObserverKernel kernel;
    kernel.grid = grid;
    if (options.allow_low_rank) kernel.low_rank = low_rank_factor_samples(by_y, grid, options.low_rank_tolerance);
    if (!kernel.low_rank) {
        kernel.by_x.resize(nodes * nodes);
        for (std::size_t i = 0; i < nodes; ++i)
            for (std::size_t m = 0; m < nodes; ++m) kernel.by_x[i * nodes + m] = by_y[m * nodes + i];
    }
    return kernel;
}

// E_{i,j} = h [sum_{i<m<j} f_{i,m} P_{m,j} + f_{i,j} P_{j,j}/2] (0 for i = j), the part of the
// th-integral without the node th = x_i; the sweep in i runs downward, so the separable
// form keeps Q_r = h [b_r(j) P_{j,j}/2 + sum_{i<m<j} b_r(m) P_{m,j}] and adds node i after it.
std::vector<double> march_observer(const ObserverKernel& kernel) {
    const std::size_t n = kernel.grid;
    const double h = 1.0 / static_cast<double>(n);
    const std::size_t rank = kernel.low_rank ? kernel.low_rank->rank : 0;
    const PackedTriangle triangle{n};
    std::vector<double> table(triangle.size(), 0.0);
    std::vector<double> source_below(n + 1, 0.0);  // S_{i, j-1}
    std::vector<double> source_here(n + 1, 0.0);   // S_{i, j}
    std::vector<double> diagonal_factor(n + 1);
    for (std::size_t i = 0; i <= n; ++i) diagonal_factor[i] = 1.0 / (1.0 - 0.25 * h * h * kernel.at(i, i));

    for (std::size_t j = 0; j <= n; ++j) {
        double* level = table.data() + triangle.column_offset(j);  // level[i] = P_{i,j}
        const double* below = j > 0 ? table.data() + triangle.column_offset(j - 1) : nullptr;
        std::array<double, kMaxLowRank> running{};
        for (std::size_t i = j + 1; i-- > 0;) {
            double explicit_part = 0.0;
            if (i < j) {
                if (rank == 0) {
                    const double* f_row = kernel.by_x.data() + i * (n + 1);
                    explicit_part =
                        h * (detail::dot(f_row + i + 1, level + i + 1, j - i - 1) + 0.5 * f_row[j] * level[j]);
                } else {
                    for (std::size_t r = 0; r < rank; ++r) explicit_part += kernel.low_rank->a[r][i] * running[r];
                }
            }
            const double f_ij = kernel.at(i, j);
            const double diagonal = i < j ? 0.5 * h * kernel.at(i, i) : 0.0;
            double value = 0.0;
            if (i > 0) {
                const double upstream = below[i - 1] + 0.5 * h * (source_below[i - 1] - f_ij + explicit_part);
                value = i < j ? upstream * diagonal_factor[i] : upstream;
            }
            level[i] = value;
            source_here[i] = -f_ij + explicit_part + diagonal * value;
            if (rank > 0) {
                const double weight = (i == j ? 0.5 : 1.0) * h * value;
                for (std::size_t r = 0; r < rank; ++r) running[r] += weight * kernel.low_rank->b[r][i];
            }
        }
        std::swap(source_below, source_here);
    }
    return table;
}

}  // namespace

ObserverGain::ObserverGain(Plant plant, std::size_t grid, std::size_t rank, std::vector<double> table)
    : plant_(std::move(plant)), grid_(grid), rank_(rank), table_(std::move(table)) {
    if (table_.size() != PackedTriangle{grid_}.size())
        throw std::invalid_argument("pide::solver::ObserverGain: expected (N+1)(N+2)/2 table values");
}

double ObserverGain::injection(double x) const {
    const double* last_level = table_.data() + PackedTriangle{grid_}.column_offset(grid_);
    const double t = std::clamp(x, 0.0, 1.0) * static_cast<double>(grid_);
    return -detail::interpolate(last_level, 0, grid_, t);
}

double ObserverGain::kernel(double x, double y) const {
    const double m = static_cast<double>(grid_);
    const double v = std::clamp(y, 0.0, 1.0) * m;
    const double t = std::min(std::clamp(x, 0.0, 1.0) * m, v);
    const std::size_t j = std::min(static_cast<std::size_t>(v), grid_ - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(t), j);
    const double a = t - static_cast<double>(i), b = v - static_cast<double>(j);
    const double p00 = kernel_node(i, j), p11 = kernel_node(i + 1, j + 1);
    if (a <= b) {
        const double p01 = kernel_node(i, j + 1);  // the triangle above the diagonal of the cell
        return p00 + b * (p01 - p00) + a * (p11 - p01);
    }
    const double p10 = kernel_node(i + 1, j);  // i < j here: the cell is off the diagonal
    return p00 + a * (p10 - p00) + b * (p11 - p10);
}

double ObserverGain::max_abs_injection() const {
    double largest = 0.0;
    for (std::size_t i = 0; i <= grid_; ++i) largest = std::max(largest, std::abs(injection_node(i)));
    return largest;
}

bool ObserverGain::all_finite() const {
    return std::all_of(table_.begin(), table_.end(), [](double v) { return std::isfinite(v); });
}

ObserverGain solve_observer_gain(const Plant& plant, std::size_t grid, const ObserverGainOptions& options) {
    if (grid < 2)
        throw std::invalid_argument("pide::solver::solve_observer_gain: grid must be at least 2, got " +
                                    std::to_string(grid));
    if (!plant.f) throw std::invalid_argument("pide::solver::solve_observer_gain: plant needs f");
    const ObserverKernel kernel = sample_kernel(plant, grid, options);
    const std::size_t rank = kernel.low_rank ? kernel.low_rank->rank : 0;
    return ObserverGain(plant, grid, rank, march_observer(kernel));
}

}  // namespace pide::solver
