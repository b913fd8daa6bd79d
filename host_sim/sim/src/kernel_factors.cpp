#include "pide/sim/kernel_factors.hpp"

#include "pide/solver/low_rank.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pide::sim {

namespace {

double node(std::size_t i, std::size_t grid) { return static_cast<double>(i) / static_cast<double>(grid); }

class CrossBuilder {
public:
    CrossBuilder(const KernelFunction& f, std::size_t grid) : f_(f), grid_(grid), n_(grid + 1) {}

    /// f(x_i, x_j) - approximation, j = 0..N; false when f is not finite on the row.
    bool residual_row(std::size_t i, std::vector<double>& out) const {
        out.resize(n_);
        for (std::size_t j = 0; j < n_; ++j) {
            const double value = f_(node(i, grid_), node(j, grid_));
            if (!std::isfinite(value)) return false;
            out[j] = value - approximation(i, j);
        }
        return true;
    }

    bool residual_column(std::size_t j, std::vector<double>& out) const {
        out.resize(n_);
        for (std::size_t i = 0; i < n_; ++i) {
            const double value = f_(node(i, grid_), node(j, grid_));
            if (!std::isfinite(value)) return false;
            out[i] = value - approximation(i, j);
        }
        return true;
    }

    /// Adds the cross a = column / pivot, b = row through the residual's (i, j).
    void add_cross(const std::vector<double>& column, const std::vector<double>& row, double pivot) {
        for (std::size_t i = 0; i < n_; ++i) factors_.a.push_back(column[i] / pivot);
        factors_.b.insert(factors_.b.end(), row.begin(), row.end());
        ++factors_.rank;
    }

    double approximation(std::size_t i, std::size_t j) const {
        double sum = 0.0;
        for (std::size_t r = 0; r < factors_.rank; ++r) sum += factors_.a[r * n_ + i] * factors_.b[r * n_ + j];
        return sum;
    }

    struct Check {
        bool finite = true;
        double largest_f = 0.0;
        double largest_residual = 0.0;
        std::size_t i = 0, j = 0;  ///< where the residual is largest
    };

    /// Every node of the triangle j >= i.
    Check check_triangle() const {
        Check check;
        for (std::size_t i = 0; i < n_; ++i) {
            for (std::size_t j = i; j < n_; ++j) {
                const double value = f_(node(i, grid_), node(j, grid_));
                if (!std::isfinite(value)) return {false, 0.0, 0.0, i, j};
                check.largest_f = std::fmax(check.largest_f, std::fabs(value));
                const double residual = std::fabs(value - approximation(i, j));
                if (residual > check.largest_residual) check = {true, check.largest_f, residual, i, j};
            }
        }
        return check;
    }

    std::size_t rank() const { return factors_.rank; }
    KernelFactors take() { return std::move(factors_); }

private:
    const KernelFunction& f_;
    std::size_t grid_, n_;
    KernelFactors factors_;
};

std::size_t index_of_largest(const std::vector<double>& values, const std::vector<bool>& skip) {
    std::size_t best = 0;
    double largest = -1.0;
    for (std::size_t k = 0; k < values.size(); ++k) {
        if (skip[k] || !(std::fabs(values[k]) > largest)) continue;
        largest = std::fabs(values[k]);
        best = k;
    }
    return best;
}

}  // namespace

KernelTriangle sample_kernel_triangle(const KernelFunction& f, std::size_t grid) {
    KernelTriangle triangle;
    triangle.grid = grid;
    triangle.values.reserve((grid + 1) * (grid + 2) / 2);
    for (std::size_t i = 0; i <= grid; ++i) {
        for (std::size_t j = i; j <= grid; ++j) {
            const double value = f(node(i, grid), node(j, grid));
            if (!std::isfinite(value))
                throw std::invalid_argument("plant kernel f is not finite at x = " + std::to_string(node(i, grid)) +
                                            ", y = " + std::to_string(node(j, grid)) + " (y >= x is used)");
            triangle.values.push_back(value);
        }
    }
    return triangle;
}

std::optional<KernelFactors> factor_kernel(const KernelFunction& f, std::size_t grid, double tol) {
    const std::size_t n = grid + 1;
    CrossBuilder builder(f, grid);
    std::vector<double> row, column;
    std::vector<bool> used_rows(n, false), used_columns(n, false);
    double scale = 0.0;  // largest |f| seen on the crosses
    std::size_t i = 0;
    while (builder.rank() < pide::solver::kMaxLowRank) {
        if (!builder.residual_row(i, row)) return std::nullopt;
        used_rows[i] = true;
        const std::size_t j = index_of_largest(row, used_columns);
        for (std::size_t k = 0; k < n; ++k) scale = std::fmax(scale, std::fabs(row[k] + builder.approximation(i, k)));
        if (!(std::fabs(row[j]) > tol * scale)) break;
        if (!builder.residual_column(j, column)) return std::nullopt;
        used_columns[j] = true;
        builder.add_cross(column, row, row[j]);
        i = index_of_largest(column, used_rows);
        if (used_rows[i]) break;
    }
    while (true) {
        const CrossBuilder::Check check = builder.check_triangle();
        if (!check.finite) return std::nullopt;
        if (check.largest_residual <= tol * check.largest_f) return builder.take();
        if (builder.rank() >= pide::solver::kMaxLowRank) return std::nullopt;
        if (!builder.residual_row(check.i, row) || !builder.residual_column(check.j, column)) return std::nullopt;
        builder.add_cross(column, row, row[check.j]);
    }
}

}  // namespace pide::sim
