#include <algorithm>
#include <cmath>
#include <utility>

#include "marching.hpp"
#include "uniform_interpolation.hpp"

namespace pide::kernels::detail {
namespace {

constexpr double kNodeSlack = 1e-9;  // [cells or levels]

// Levels s_k = k h/D1: the characteristic through (s_{k+1}, y_j) starts at
// (s_k, y_{j+1}), so J is transported without interpolation; only the last,
// partial step to s = 1 (when N D1 is not whole) interpolates along the level.
template <std::size_t Rank, bool Dense>
JMarch march_j_path(const SampledPlant& plant, const KMarch& k, double input_delay_s, double state_delay_s,
                    std::vector<double> storage) {
    using Integral = RowIntegral<Rank, Dense>;
    const std::size_t n = plant.grid;
    const std::size_t nodes = n + 1;
    const double h = plant.step;
    const double cells = static_cast<double>(n);
    const double level_step = h / input_delay_s;  // [s]
    const double levels_exact = cells * input_delay_s;
    auto whole_levels = static_cast<std::size_t>(levels_exact + kNodeSlack);
    double remainder = 1.0 - static_cast<double>(whole_levels) * level_step;  // [s] of the partial step
    if (remainder < kNodeSlack * level_step) remainder = 0.0;

    JMarch result;
    result.j_table = std::move(storage);
    result.j_table.resize(nodes * nodes);  // every row is written below
    result.level_s.reserve(whole_levels + 2);
    std::vector<double> j_below(k.k_table.begin(), k.k_table.begin() + static_cast<std::ptrdiff_t>(nodes));
    std::vector<double> j_here(nodes, 0.0);
    std::vector<double> integral_below(nodes, 0.0);  // I(s_k, y_j)
    std::vector<double> integral_here(nodes, 0.0);   // I(s_{k+1}, y_j)

    // G(s, 1), with Gam known on the uniform levels 0..known.
    const double gamma_shift = state_delay_s * cells;  // D2/D1 [levels]
    auto g_top = [&](double s, std::size_t known) {
        const double f_argument = state_delay_s - input_delay_s * s;  // D2 (1 - r s)
        if (f_argument >= 0.0) {
            if (f_argument * cells > cells + kNodeSlack) return 0.0;
            return interpolate(k.f_boundary.data(), 0, n, f_argument * cells);
        }
        return interpolate(result.gamma_levels.data(), 0, known, s / level_step - gamma_shift);
    };
    auto integrate_level = [&](const std::vector<double>& row, std::vector<double>& integral_row) {
        Integral integral(plant, row.data(), 0);
        for (std::size_t j = 0; j < nodes; ++j) {
            integral_row[j] = integral.explicit_part(j) + integral.diagonal(j) * row[j];
            integral.commit(j, row[j]);
        }
    };
    std::size_t rows_written = 0;  // table rows n/N < rows_written are filled
    auto finish_level = [&](double s, const std::vector<double>& row, const std::vector<double>& row_before) {
        const double s_before = result.level_s.empty() ? s : result.level_s.back();
        result.level_s.push_back(s);
        result.j0_levels.push_back(row[0]);
        result.gamma_levels.push_back(state_delay_s * trapezoid_with_c(plant, row.data()));
        while (rows_written <= n && static_cast<double>(rows_written) * h <= s + kNodeSlack * level_step) {
            const double weight = s > s_before ? (static_cast<double>(rows_written) * h - s_before) / (s - s_before) : 1.0;
            double* out = result.j_table.data() + rows_written * nodes;
            for (std::size_t j = 0; j < nodes; ++j) out[j] = row_before[j] + weight * (row[j] - row_before[j]);
            ++rows_written;
        }
    };

    integrate_level(j_below, integral_below);
    finish_level(0.0, j_below, j_below);

    const double half = 0.5 * h;  // (level_step D1)/2
    for (std::size_t level = 0; level < whole_levels; ++level) {
        const double s_next = remainder == 0.0 && level + 1 == whole_levels ? 1.0 : static_cast<double>(level + 1) * level_step;
        Integral integral(plant, j_here.data(), 0);
        for (std::size_t j = 0; j < n; ++j) {
            const double explicit_part = integral.explicit_part(j);
            const double diagonal = integral.diagonal(j);
            const double scale = j == 0 ? 1.0 : plant.implicit_inverse[j];  // 1/(1 - half diagonal)
            const double value = (j_below[j + 1] + half * (integral_below[j + 1] + explicit_part)) * scale;
            j_here[j] = value;
            integral.commit(j, value);
            integral_here[j] = explicit_part + diagonal * value;
        }
        {  // y = 1: the characteristic enters exactly at this level.
            const double value = g_top(s_next, level) / state_delay_s;
            j_here[n] = value;
            integral_here[n] = integral.explicit_part(n) + integral.diagonal(n) * value;
        }
        std::swap(integral_below, integral_here);
        std::swap(j_below, j_here);
        finish_level(s_next, j_below, j_here);
    }

    if (remainder > 0.0) {
        // Partial step: feet at y_j + D1 remainder, between nodes j and j+1 (centred cubic).
        const double offset = input_delay_s * remainder * cells;  // [cells] in (0, 1)
        const double partial_half = 0.5 * remainder * input_delay_s;
        const std::size_t known = result.gamma_levels.size() - 1;
        Integral integral(plant, j_here.data(), 0);
        for (std::size_t j = 0; j < n; ++j) {
            const double explicit_part = integral.explicit_part(j);
            const double diagonal = integral.diagonal(j);
            const Stencil stencil = lagrange_stencil(static_cast<double>(j) + offset, 0, n);
            const double j_foot = apply(stencil, j_below.data());
            const double i_foot = apply(stencil, integral_below.data());
            const double value =
                (j_foot + partial_half * (i_foot + explicit_part)) / (1.0 - partial_half * diagonal);
            j_here[j] = value;
            integral.commit(j, value);
        }
        j_here[n] = g_top(1.0, known) / state_delay_s;
        finish_level(1.0, j_here, j_below);
    }
    return result;
}

}  // namespace

JMarch march_j(const SampledPlant& plant, const KMarch& k, double input_delay_s, double state_delay_s,
               std::vector<double> storage) {
    return with_row_integral(plant, [&]<std::size_t Rank, bool Dense>() {
        return march_j_path<Rank, Dense>(plant, k, input_delay_s, state_delay_s, std::move(storage));
    });
}

}  // namespace pide::kernels::detail
