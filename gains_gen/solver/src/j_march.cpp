#include <algorithm>
#include <cmath>
#include <utility>

#include "marching.hpp"
#include "uniform_interpolation.hpp"

namespace pide::kernels::detail {
namespace {

constexpr double kNodeSlack = 1e-9;  // [cells]

}  // namespace

std::size_t j_substeps(double input_delay_s) {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(input_delay_s - kNodeSlack)));
}

JMarch march_j(const SampledPlant& plant, const KMarch& k, double input_delay_s, double state_delay_s) {
    const std::size_t n = plant.grid;
    const std::size_t nodes = n + 1;
    const double cells = static_cast<double>(n);
    const std::size_t substeps = j_substeps(input_delay_s);
    const std::size_t levels = substeps * n;  // sub-levels s_k = k h/substeps, k = 0..levels
    const double sub_step = plant.step / static_cast<double>(substeps);
    const double foot_offset = input_delay_s / static_cast<double>(substeps);  // [cells] <= 1

    JMarch result;
    result.j_table.assign(nodes * nodes, 0.0);
    result.gamma.assign(nodes, 0.0);
    std::vector<double> j_below(k.k_table.begin(), k.k_table.begin() + static_cast<std::ptrdiff_t>(nodes));
    std::vector<double> j_here(nodes, 0.0);
    std::vector<double> integral_below(nodes, 0.0);  // I(s_k, y_j)
    std::vector<double> integral_here(nodes, 0.0);   // I(s_{k+1}, y_j)
    std::vector<double> integral_top(levels + 1, 0.0);  // I(s_k, 1)
    std::vector<double> gamma(levels + 1, 0.0);          // Gam(s_k)

    // G(s, 1) for s = t sub_step, with Gam known on sub-levels 0..known.
    const double gamma_shift = state_delay_s / input_delay_s / sub_step;  // D2/D1 [sub-levels]
    auto g_top = [&](double t, std::size_t known) {
        const double f_argument = state_delay_s - input_delay_s * t * sub_step;  // D2 (1 - r s)
        if (f_argument >= 0.0) {
            if (f_argument * cells > cells + kNodeSlack) return 0.0;
            return interpolate(k.f_boundary.data(), 0, n, f_argument * cells);
        }
        return interpolate(gamma.data(), 0, known, t - gamma_shift);
    };
    auto finish_level = [&](std::size_t level, const std::vector<double>& row) {
        integral_top[level] = integral_below[n];
        gamma[level] = state_delay_s * trapezoid_with_c(plant, row.data());
        if (level % substeps == 0) std::copy(row.begin(), row.end(), result.j_table.begin() + static_cast<std::ptrdiff_t>(level / substeps * nodes));
    };

    {
        RowIntegral integral(plant, j_below.data(), 0);
        for (std::size_t j = 0; j < nodes; ++j) {
            integral_below[j] = integral.explicit_part(j) + integral.diagonal(j) * j_below[j];
            integral.commit(j, j_below[j]);
        }
        finish_level(0, j_below);
    }

    // Centred stencil of node 1 (foot in its middle interval); node j >= 1 shifts it by j - 1.
    const Stencil centred = lagrange_stencil(1.0 + foot_offset, 0, n);
    const double half_step = 0.5 * sub_step * input_delay_s;
    for (std::size_t level = 0; level < levels; ++level) {
        RowIntegral integral(plant, j_here.data(), 0);
        for (std::size_t j = 0; j < nodes; ++j) {
            const double explicit_part = integral.explicit_part(j);
            const double diagonal = integral.diagonal(j);
            const double foot_cells = static_cast<double>(j) + foot_offset;
            double value = 0.0;
            if (foot_cells <= cells + kNodeSlack) {
                Stencil stencil = centred;
                if (j == 0 || j - 1 + centred.first + centred.count > nodes) stencil = lagrange_stencil(foot_cells, 0, n);
                else stencil.first += j - 1;
                const double j_foot = apply(stencil, j_below.data());
                const double i_foot = apply(stencil, integral_below.data());
                value = (j_foot + half_step * (i_foot + explicit_part)) / (1.0 - half_step * diagonal);
            } else {
                // Enters through y = 1 at s* = s_{level+1} - (1 - y_j)/D1.
                const double back = static_cast<double>(n - j) / foot_offset;  // [sub-levels] < 1
                const double entry = static_cast<double>(level + 1) - back;
                const double j_entry = g_top(entry, level) / state_delay_s;
                const double i_entry = interpolate(integral_top.data(), 0, level, entry);
                const double half = 0.5 * (1.0 - static_cast<double>(j) * plant.step);
                value = (j_entry + half * (i_entry + explicit_part)) / (1.0 - half * diagonal);
            }
            j_here[j] = value;
            integral.commit(j, value);
            integral_here[j] = explicit_part + diagonal * value;
        }
        std::swap(integral_below, integral_here);
        std::swap(j_below, j_here);
        finish_level(level + 1, j_below);
    }
    for (std::size_t level = 0; level <= n; ++level) result.gamma[level] = gamma[level * substeps];
    return result;
}

}  // namespace pide::kernels::detail
