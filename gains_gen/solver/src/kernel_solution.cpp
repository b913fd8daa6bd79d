#include <stdexcept>
#include "pide/solver/kernel_solution.hpp"
#include "pide/solver/packed_triangle.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "eno_interpolation.hpp"
#include "kink_lines.hpp"
#include "uniform_interpolation.hpp"

namespace pide::solver {
namespace {

constexpr double kDomainSlack = 1e-12;

/// Linear interpolation on the triangles of the cell split along the x = y
/// direction, so a point with x <= y never reads a node with x > y.
template <class NodeValue>
double triangle_interpolation(NodeValue value, std::size_t grid, double x, double y) {
    const double cells = static_cast<double>(grid);
    const double tx = std::clamp(x, 0.0, 1.0) * cells;
    const double ty = std::clamp(y, 0.0, 1.0) * cells;
    const std::size_t i = std::min(static_cast<std::size_t>(tx), grid - 1);
    const std::size_t j = std::min(static_cast<std::size_t>(ty), grid - 1);
    const double fx = tx - static_cast<double>(i);
    const double fy = ty - static_cast<double>(j);
    const double v00 = value(i, j);
    const double v11 = value(i + 1, j + 1);
    if (fx <= fy) return v00 + fx * (v11 - v00) + (fy - fx) * (value(i, j + 1) - v00);
    return v00 + fy * (v11 - v00) + (fx - fy) * (value(i + 1, j) - v00);
}

}  // namespace

KernelSolution::KernelSolution(MarchedKernels kernels)
    : kernels_(std::move(kernels)),
      j1_kinks_(detail::j_row_kinks(kernels_.input_delay_s, kernels_.state_delay_s, 1.0)),
      j0_kinks_(detail::j0_kinks(kernels_.input_delay_s, kernels_.state_delay_s)) {
    const std::size_t nodes = kernels_.grid + 1;
    y_nodes_.resize(nodes);
    for (std::size_t i = 0; i < nodes; ++i) y_nodes_[i] = static_cast<double>(i) / static_cast<double>(kernels_.grid);
    j1_row_.assign(kernels_.j_table.end() - static_cast<std::ptrdiff_t>(nodes), kernels_.j_table.end());
    for (std::size_t i = 0; i < nodes; ++i) {
        const double y = static_cast<double>(i) / static_cast<double>(kernels_.grid);
        max_abs_ = std::max({max_abs_, std::abs(j1_row_[i]), std::abs(g1(y))});
    }
    for (double value : kernels_.j0_levels) max_abs_ = std::max(max_abs_, std::abs(value));
}

double KernelSolution::k_node(std::size_t i, std::size_t j) const {
    if (!has_surfaces()) throw std::logic_error("pide::solver::KernelSolution: solved without surfaces");
    return kernels_.k_table[PackedTriangle{kernels_.grid}.row_offset(i) + (j - i)];
}

double KernelSolution::j_node(std::size_t n, std::size_t j) const {
    if (!has_surfaces()) throw std::logic_error("pide::solver::KernelSolution: solved without surfaces");
    return kernels_.j_table[n * (kernels_.grid + 1) + j];
}

double KernelSolution::k(double x, double y) const {
    return triangle_interpolation([this](std::size_t i, std::size_t j) { return k_node(i, j); }, kernels_.grid,
                                  std::min(x, y), y);
}

double KernelSolution::j(double s, double y) const {
    return triangle_interpolation([this](std::size_t n, std::size_t j) { return j_node(n, j); }, kernels_.grid, s, y);
}

double KernelSolution::j1(double y) const {
    return detail::interpolate_eno(y_nodes_, j1_row_, std::clamp(y, 0.0, 1.0), j1_kinks_);
}

double KernelSolution::j0(double s) const {
    return detail::interpolate_eno(kernels_.level_s, kernels_.j0_levels, std::clamp(s, 0.0, 1.0), j0_kinks_);
}

double KernelSolution::f_boundary(double x) const {
    // The centred stencil of the K march's inflow, so K(x,1) = F(x,1)/D2 holds exactly.
    if (x > 1.0 + kDomainSlack) return 0.0;
    const double t = std::clamp(x, 0.0, 1.0) * static_cast<double>(kernels_.grid);
    return detail::interpolate(kernels_.f_boundary.data(), 0, kernels_.grid, t);
}

double KernelSolution::f_kernel(double x, double y) const { return f_boundary(x + kernels_.state_delay_s * y); }

double KernelSolution::gamma(double s) const {
    return detail::interpolate_eno(kernels_.level_s, kernels_.gamma_levels, std::clamp(s, 0.0, 1.0));
}

double KernelSolution::g(double s, double y) const {
    // y >= r s  <=>  D2 y >= D1 s:  F(0, y - r s) = Fb(D2 y - D1 s); else Gam(s - y/r).
    const double f_argument = kernels_.state_delay_s * y - kernels_.input_delay_s * s;
    if (f_argument >= 0.0) return f_boundary(f_argument);
    return gamma(s - kernels_.state_delay_s * y / kernels_.input_delay_s);
}

double KernelSolution::g1(double y) const { return g(1.0, y); }

bool KernelSolution::all_finite() const {
    auto finite = [](const std::vector<double>& values) {
        return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
    };
    return finite(kernels_.k_table) && finite(kernels_.j_table) && finite(kernels_.f_boundary) &&
           finite(kernels_.j0_levels) && finite(kernels_.gamma_levels);
}

}  // namespace pide::solver
