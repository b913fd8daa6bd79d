#include "pide/solver/low_rank.hpp"

#include "pide/solver/cross_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace pide::solver {

std::optional<LowRank> low_rank_factor_samples(const std::vector<double>& samples_by_y, std::size_t grid,
                                               double relative_tolerance) {
    const std::size_t nodes = grid + 1;
    if (samples_by_y.size() != nodes * nodes)
        throw std::invalid_argument("pide::solver::low_rank_factor_samples: expected (grid+1)^2 samples");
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

namespace {

constexpr std::size_t kLatticeCells = 64;
constexpr std::size_t kRookSearches = 6;

}  // namespace

std::optional<LowRank> cross_approximation(const std::function<double(double, double)>& f, std::size_t grid,
                                           double relative_tolerance, std::size_t max_rank) {
    if (grid < 1) throw std::invalid_argument("pide::solver::cross_approximation: grid must be >= 1");
    CrossBuilder builder(f, grid);
    const std::size_t nodes = builder.nodes();
    std::vector<char> used_rows(nodes, 0), no_columns(nodes, 0), no_rows(nodes, 0);
    std::vector<double> row, column;

    // The check lattice: every `stride`-th node and the last one.
    const std::size_t stride = std::max<std::size_t>(1, grid / kLatticeCells);
    std::vector<std::size_t> lattice;
    for (std::size_t k = 0; k < nodes; k += stride) lattice.push_back(k);
    if (lattice.back() != grid) lattice.push_back(grid);

    // A cross through the rook pivot found from row `start`; false when the
    // pivot is at most the threshold (nothing added), nullopt on a non-finite sample.
    auto add_cross_from = [&](std::size_t start) -> std::optional<bool> {
        std::size_t j = start;
        std::size_t i = 0;
        for (std::size_t search = 0;; ++search) {
            if (!builder.residual_row(j, row)) return std::nullopt;
            i = index_of_largest(row, no_columns);
            if (!builder.residual_column(i, column)) return std::nullopt;
            const std::size_t best_row = index_of_largest(column, no_rows);
            if (best_row == j || search + 1 == kRookSearches || !(std::abs(column[best_row]) > std::abs(row[i]))) break;
            j = best_row;
        }
        const double pivot = row[i];
        if (!(std::abs(pivot) > relative_tolerance * builder.largest())) return false;
        used_rows[j] = 1;
        builder.add_cross(row, column, pivot);
        return true;
    };

    std::size_t start = 0;
    for (;;) {
        // Crosses until the pivot falls to the threshold.
        for (;;) {
            if (builder.factors().rank == max_rank) break;
            const std::optional<bool> added = add_cross_from(start);
            if (!added) return std::nullopt;
            if (!*added) break;
            start = index_of_largest(builder.factors().b.back(), used_rows);
            if (start == nodes) break;
        }
        // The residual on the lattice.
        double worst = 0.0;
        std::size_t worst_row = nodes;
        for (std::size_t j : lattice) {
            for (std::size_t i : lattice) {
                const std::optional<CrossBuilder::Entry> entry = builder.residual_at(i, j);
                if (!entry) return std::nullopt;
                if (std::abs(entry->residual) > worst) {
                    worst = std::abs(entry->residual);
                    worst_row = j;
                }
            }
        }
        const double threshold = relative_tolerance * builder.largest();
        if (worst <= threshold) {
            LowRank factors = builder.take();
            factors.relative_error = factors.rank == 0 && builder.largest() == 0.0 ? 0.0 : worst / builder.largest();
            return factors;
        }
        if (builder.factors().rank == max_rank) return std::nullopt;
        const std::optional<bool> added = add_cross_from(worst_row);
        if (!added) return std::nullopt;
        if (!*added) return std::nullopt;  // the lattice's worst row has no pivot above the threshold: cannot happen
        start = index_of_largest(builder.factors().b.back(), used_rows);
        if (start == nodes) start = worst_row;
    }
}

std::optional<LowRank> low_rank_factor(const std::function<double(double, double)>& f, std::size_t grid,
                                       double relative_tolerance) {
    if (grid < 1) throw std::invalid_argument("pide::solver::low_rank_factor: grid must be >= 1");
    const std::size_t nodes = grid + 1;
    const double step = 1.0 / static_cast<double>(grid);
    std::vector<double> samples(nodes * nodes);
    for (std::size_t j = 0; j < nodes; ++j)
        for (std::size_t i = 0; i < nodes; ++i)
            samples[j * nodes + i] = f(static_cast<double>(i) * step, static_cast<double>(j) * step);
    return low_rank_factor_samples(samples, grid, relative_tolerance);
}

}  // namespace pide::solver
