#include "pide/sim/kernel_factors.hpp"

#include "pide/solver/cross_builder.hpp"
#include "pide/solver/low_rank.hpp"
#include "pide/solver/packed_triangle.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pide::sim {

namespace {

double node(std::size_t i, std::size_t grid) { return static_cast<double>(i) / static_cast<double>(grid); }

struct TriangleCheck {
    bool finite = true;
    double largest_f = 0.0;
    double largest_residual = 0.0;
    std::size_t i = 0, j = 0;  ///< where the residual is largest
};

/// The residual on every node of the triangle j >= i.
TriangleCheck check_triangle(pide::solver::CrossBuilder& builder) {
    TriangleCheck check;
    const std::size_t n = builder.nodes();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i; j < n; ++j) {
            const std::optional<pide::solver::CrossBuilder::Entry> entry = builder.residual_at(i, j);
            if (!entry) return {false, 0.0, 0.0, i, j};
            check.largest_f = std::fmax(check.largest_f, std::fabs(entry->sample));
            const double residual = std::fabs(entry->residual);
            if (residual > check.largest_residual) check = {true, check.largest_f, residual, i, j};
        }
    }
    return check;
}

/// The factors as rank x (N+1) rows, a[r][i] at x_i and b[r][j] at y_j.
KernelFactors flattened(pide::solver::LowRank factors) {
    KernelFactors flat;
    flat.rank = factors.rank;
    for (std::size_t r = 0; r < factors.rank; ++r) {
        flat.a.insert(flat.a.end(), factors.a[r].begin(), factors.a[r].end());
        flat.b.insert(flat.b.end(), factors.b[r].begin(), factors.b[r].end());
    }
    return flat;
}

}  // namespace

KernelTriangle sample_kernel_triangle(const KernelFunction& f, std::size_t grid) {
    KernelTriangle triangle;
    triangle.grid = grid;
    triangle.values.reserve(pide::solver::PackedTriangle{grid}.size());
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
    using pide::solver::index_of_largest;
    constexpr std::size_t max_rank = pide::solver::kMaxLowRank;
    pide::solver::CrossBuilder builder(f, grid);
    const std::size_t n = builder.nodes();
    std::vector<double> along_y, along_x;  // the residual at x = x_i over y, at y = y_j over x
    std::vector<char> used_x(n, 0), used_y(n, 0);
    // Partial pivoting: the residual at x_i, its largest entry y_j, the residual at y_j,
    // and the next x_i where that is largest; until the pivot is at most tol max |f| seen.
    std::size_t i = 0;
    while (builder.factors().rank < max_rank) {
        if (!builder.residual_column(i, along_y)) return std::nullopt;
        used_x[i] = 1;
        const std::size_t j = index_of_largest(along_y, used_y);
        if (j == n || !(std::fabs(along_y[j]) > tol * builder.largest())) break;
        if (!builder.residual_row(j, along_x)) return std::nullopt;
        used_y[j] = 1;
        builder.add_cross(along_x, along_y, along_y[j]);
        i = index_of_largest(along_x, used_x);
        if (i == n) break;
    }
    while (true) {
        const TriangleCheck check = check_triangle(builder);
        if (!check.finite) return std::nullopt;
        if (check.largest_residual <= tol * check.largest_f) return flattened(builder.take());
        if (builder.factors().rank >= max_rank) return std::nullopt;
        if (!builder.residual_column(check.i, along_y) || !builder.residual_row(check.j, along_x)) return std::nullopt;
        builder.add_cross(along_x, along_y, along_y[check.j]);
    }
}

}  // namespace pide::sim
