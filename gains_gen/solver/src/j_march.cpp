#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <utility>

#include "eno_interpolation.hpp"
#include "kink_lines.hpp"
#include "kink_quadrature.hpp"
#include "marching.hpp"
#include "pide/quadrature.hpp"
#include "uniform_interpolation.hpp"

namespace pide::solver::detail {
namespace {

constexpr double kNodeSlack = 1e-9;  // [cells or levels]

// Levels s_k = k h/D1: the characteristic through (s_{k+1}, y_j) starts at
// (s_k, y_{j+1}), so J is transported without interpolation; only the last,
// partial step to s = 1 (when N D1 is not whole) interpolates along the level,
// on the smooth piece of the foot between the kinks of kink_lines.hpp. The
// integrals in y carry the kink masses of kink_quadrature.hpp.
//
// The inflow J(s,1) = Gam(s - D2/D1)/D2 (branch s > D2/D1) reads Gam at
// t = s/level_step - N D2 [levels]. When t is past the last finished level
// (N D2 < 1, or the partial step with D1 (1 - s_K) > D2) the level in progress
// is a node of the interpolation: its Gam = Gam_rest + D2 (h/2) c(1) J(s,1),
// Gam_rest from the row without y = 1, so with the stencil weight w on it
//     J(s,1) = (sum_known w_m Gam_m + w Gam_rest) / (D2 - w D2 (h/2) c(1)).
template <std::size_t Rank, bool Dense>
JMarch march_j_path(const SampledPlant& plant, const KMarch& k, double input_delay_s, double state_delay_s,
                    bool surfaces) {
    using Integral = RowIntegral<Rank, Dense>;
    const std::size_t n = plant.grid;
    const std::size_t nodes = n + 1;
    const double h = plant.step;
    const double* c = plant.c_nodes.data();
    const double cells = static_cast<double>(n);
    const double level_step = h / input_delay_s;  // [s]
    const double levels_exact = cells * input_delay_s;
    auto whole_levels = static_cast<std::size_t>(levels_exact + kNodeSlack);
    double remainder = 1.0 - static_cast<double>(whole_levels) * level_step;  // [s] of the partial step
    if (remainder < kNodeSlack * level_step) remainder = 0.0;

    JMarch result;
    // Every row is written below (without surfaces only the last, into the only row).
    result.j_table.resize(surfaces ? nodes * nodes : nodes);
    result.level_s.reserve(whole_levels + 2);
    std::vector<double> j_below(k.k_table.begin(), k.k_table.begin() + static_cast<std::ptrdiff_t>(nodes));
    std::vector<double> j_here(nodes, 0.0);
    std::vector<double> integral_below(nodes, 0.0);  // I(s_k, y_j)
    std::vector<double> integral_here(nodes, 0.0);   // I(s_{k+1}, y_j)

    // Kinks of the row at level position p = s/level_step [cells]: N c - p.
    const auto constants = j_kink_constants(state_delay_s);
    auto row_kinks = [&](double position) {
        KinkList list;
        for (double constant : constants) {
            const double at = cells * constant - position;
            if (at > 0.0 && at < cells) list.add(at);
        }
        return list;
    };
    auto c_at = [c](std::size_t m) { return c[m]; };
    // Gam = D2 \int_0^1 J c dy (trapezoid and kink masses); Gam_rest without the node y = 1.
    auto gamma = [&](const std::vector<double>& row, const KinkMasses& masses) {
        return state_delay_s * (trapezoid_with_c(plant, row.data()) + masses.sum_below(n, c_at));
    };
    const double gamma_top_weight = state_delay_s * 0.5 * h * c[n];
    auto gamma_rest = [&](const std::vector<double>& row, const KinkMasses& masses) {
        return gamma(row, masses) - gamma_top_weight * row[n];
    };

    // J(s,1) at level position `position`, Gam finished on the uniform levels 0..known,
    // rest() = Gam_rest of the level in progress (needed when `position` is past `known`).
    const double gamma_shift = state_delay_s * cells;  // D2/D1 [levels]
    auto j_top = [&](double s, double position, std::size_t known, auto rest) {
        const double f_argument = state_delay_s - input_delay_s * s;  // D2 (1 - r s)
        if (f_argument >= 0.0) {
            if (f_argument * cells > cells + kNodeSlack) return 0.0;
            return interpolate(k.f_boundary.data(), 0, n, f_argument * cells) / state_delay_s;
        }
        const double t = position - gamma_shift;
        if (t <= static_cast<double>(known) + kNodeSlack)
            return interpolate(result.gamma_levels.data(), 0, known, t) / state_delay_s;
        // Nodes known-2..known and the level in progress at `position`.
        const std::size_t count = std::min<std::size_t>(3, known + 1);
        double node_at[4];
        for (std::size_t m = 0; m < count; ++m) node_at[m] = static_cast<double>(known + 1 - count + m);
        node_at[count] = position;
        double sum = 0.0;
        for (std::size_t m = 0; m < count; ++m)
            sum +=
                pide::quadrature::lagrange_value(node_at, count + 1, m, t) * result.gamma_levels[known + 1 - count + m];
        const double own = pide::quadrature::lagrange_value(node_at, count + 1, count, t);
        return (sum + own * rest()) / (state_delay_s - own * gamma_top_weight);
    };
    auto integrate_level = [&](const std::vector<double>& row, const KinkMasses& masses,
                               std::vector<double>& integral_row) {
        Integral integral(plant, row.data(), 0);
        for (std::size_t j = 0; j < nodes; ++j) {
            auto f_column = [&](std::size_t m) { return integral.f_at(m, j); };
            integral_row[j] = integral.explicit_part(j) + masses.sum_below(j, f_column) + integral.diagonal(j) * row[j];
            integral.commit(j, row[j]);
        }
    };
    std::size_t rows_written = 0;  // table rows n/N < rows_written are filled
    auto finish_level = [&](double s, const std::vector<double>& row, const std::vector<double>& row_before,
                            double gamma_value) {
        const double s_before = result.level_s.empty() ? s : result.level_s.back();
        result.level_s.push_back(s);
        result.j0_levels.push_back(row[0]);
        result.gamma_levels.push_back(gamma_value);
        while (rows_written <= n && static_cast<double>(rows_written) * h <= s + kNodeSlack * level_step) {
            const double weight =
                s > s_before ? (static_cast<double>(rows_written) * h - s_before) / (s - s_before) : 1.0;
            if (!surfaces && rows_written < n) {
                ++rows_written;
                continue;
            }
            double* out = result.j_table.data() + (surfaces ? rows_written * nodes : 0);
            for (std::size_t j = 0; j < nodes; ++j) out[j] = row_before[j] + weight * (row[j] - row_before[j]);
            ++rows_written;
        }
    };

    KinkList kinks_below = row_kinks(0.0);  // K's kink y = D2 (D2 < 1)
    {
        const KinkMasses& masses = k.row0_masses;
        integrate_level(j_below, masses, integral_below);
        finish_level(0.0, j_below, j_below, gamma(j_below, masses));
    }

    const double half = 0.5 * h;  // (level_step D1)/2
    auto level_position = [&](std::size_t level) {
        const bool last = remainder == 0.0 && level + 1 == whole_levels;
        return last ? levels_exact : static_cast<double>(level + 1);
    };
    auto level_s_next = [&](std::size_t level) {
        const bool last = remainder == 0.0 && level + 1 == whole_levels;
        return last ? 1.0 : static_cast<double>(level + 1) * level_step;
    };
    // A level whose kinks all sit on nodes (or outside) has no kink masses, so
    // it needs nothing of the level below but the nodes of its characteristics.
    auto without_masses = [&](std::size_t level) {
        for (double t : row_kinks(level_position(level))) {
            const double fraction = t - std::floor(t);
            if (fraction >= kKinkSlack && fraction <= 1.0 - kKinkSlack) return false;
        }
        return true;
    };
    const KinkMasses no_masses{};
    // Wavefront over up to kWavefrontDepth such levels (one sweep of t): level
    // L+q computes node t - q, which needs level L+q-1 at node t - q + 1, done
    // earlier in the same sweep. Each f row (dense path) is read by the block's
    // levels within a few nodes of each other (from cache), and the running sums
    // of consecutive levels (separable path) are independent chains. Every node
    // is computed exactly as in the level-by-level march.
    constexpr std::size_t kWavefrontDepth = 8;
    std::vector<std::vector<double>> block_rows(kWavefrontDepth + 1, std::vector<double>(nodes, 0.0));
    std::vector<std::vector<double>> block_integrals(kWavefrontDepth + 1, std::vector<double>(nodes, 0.0));
    auto wavefront = [&](std::size_t first, std::size_t depth) {
        std::swap(block_rows[0], j_below);
        std::swap(block_integrals[0], integral_below);
        std::array<std::optional<Integral>, kWavefrontDepth> integrals;
        for (std::size_t q = 0; q < depth; ++q) integrals[q].emplace(plant, block_rows[q + 1].data(), 0);
        for (std::size_t t = 0; t < n + depth; ++t) {
            for (std::size_t q = 0; q < depth && q <= t; ++q) {
                const std::size_t j = t - q;
                if (j > n) continue;
                Integral& integral = *integrals[q];
                const std::vector<double>& below = block_rows[q];
                const std::vector<double>& integral_below_q = block_integrals[q];
                std::vector<double>& here = block_rows[q + 1];
                std::vector<double>& integral_here_q = block_integrals[q + 1];
                if (j < n) {
                    auto f_column = [&](std::size_t m) { return integral.f_at(m, j); };
                    const double explicit_part = integral.explicit_part(j) + no_masses.sum_below(j, f_column);
                    const double diagonal = integral.diagonal(j);
                    const double scale = j == 0 ? 1.0 : plant.implicit_inverse[j];
                    const double value = (below[j + 1] + half * (integral_below_q[j + 1] + explicit_part)) * scale;
                    here[j] = value;
                    integral.commit(j, value);
                    integral_here_q[j] = explicit_part + diagonal * value;
                    continue;
                }
                const std::size_t level = first + q;
                here[n] = 0.0;
                auto rest = [&] { return gamma_rest(here, no_masses); };
                const double value = j_top(level_s_next(level), level_position(level), level, rest);
                auto f_column = [&](std::size_t m) { return integral.f_at(m, n); };
                here[n] = value;
                integral_here_q[n] =
                    integral.explicit_part(n) + no_masses.sum_below(n, f_column) + integral.diagonal(n) * value;
                finish_level(level_s_next(level), here, below, gamma(here, no_masses));
            }
        }
        std::swap(block_rows[depth], j_below);
        std::swap(block_integrals[depth], integral_below);
        kinks_below = row_kinks(level_position(first + depth - 1));
    };
    for (std::size_t level = 0; level < whole_levels;) {
        std::size_t depth = 0;
        while (depth < kWavefrontDepth && level + depth < whole_levels && without_masses(level + depth)) ++depth;
        if (depth >= 2) {
            wavefront(level, depth);
            level += depth;
            continue;
        }
        const bool last = remainder == 0.0 && level + 1 == whole_levels;
        const double s_next = last ? 1.0 : static_cast<double>(level + 1) * level_step;
        const double position = last ? levels_exact : static_cast<double>(level + 1);
        const KinkList kinks_here = row_kinks(position);
        const KinkMasses masses = kink_masses(kinks_here, 0, n, j_below.data(), 0, n, kinks_below, 1.0, h);
        Integral integral(plant, j_here.data(), 0);
        for (std::size_t j = 0; j < n; ++j) {
            auto f_column = [&](std::size_t m) { return integral.f_at(m, j); };
            const double explicit_part = integral.explicit_part(j) + masses.sum_below(j, f_column);
            const double diagonal = integral.diagonal(j);
            const double scale = j == 0 ? 1.0 : plant.implicit_inverse[j];  // 1/(1 - half diagonal)
            const double value = (j_below[j + 1] + half * (integral_below[j + 1] + explicit_part)) * scale;
            j_here[j] = value;
            integral.commit(j, value);
            integral_here[j] = explicit_part + diagonal * value;
        }
        j_here[n] = 0.0;
        auto rest = [&] { return gamma_rest(j_here, masses); };
        {  // y = 1: the characteristic enters exactly at this level.
            const double value = j_top(s_next, position, level, rest);
            auto f_column = [&](std::size_t m) { return integral.f_at(m, n); };
            j_here[n] = value;
            integral_here[n] = integral.explicit_part(n) + masses.sum_below(n, f_column) + integral.diagonal(n) * value;
        }
        std::swap(integral_below, integral_here);
        std::swap(j_below, j_here);
        kinks_below = kinks_here;
        finish_level(s_next, j_below, j_here, gamma(j_below, masses));
        ++level;
    }

    if (remainder > 0.0) {
        // Partial step: feet at y_j + D1 remainder, between nodes j and j+1 (ENO cubic on the foot's piece).
        const double offset = input_delay_s * remainder * cells;  // [cells] in (0, 1)
        const double partial_half = 0.5 * remainder * input_delay_s;
        const std::size_t known = result.gamma_levels.size() - 1;
        const KinkList kinks_here = row_kinks(levels_exact);
        const KinkMasses masses = kink_masses(kinks_here, 0, n, j_below.data(), 0, n, kinks_below, offset, h);
        std::vector<double> node_cells(nodes);
        for (std::size_t j = 0; j < nodes; ++j) node_cells[j] = static_cast<double>(j);
        Integral integral(plant, j_here.data(), 0);
        for (std::size_t j = 0; j < n; ++j) {
            auto f_column = [&](std::size_t m) { return integral.f_at(m, j); };
            const double explicit_part = integral.explicit_part(j) + masses.sum_below(j, f_column);
            const double diagonal = integral.diagonal(j);
            const Weights foot =
                kinked_weights(node_cells, j_below.data(), static_cast<double>(j) + offset, kinks_below);
            const double j_foot = foot.apply(j_below.data());
            const double i_foot = foot.apply(integral_below.data());
            const double value = (j_foot + partial_half * (i_foot + explicit_part)) / (1.0 - partial_half * diagonal);
            j_here[j] = value;
            integral.commit(j, value);
        }
        j_here[n] = 0.0;
        auto rest = [&] { return gamma_rest(j_here, masses); };
        j_here[n] = j_top(1.0, levels_exact, known, rest);
        finish_level(1.0, j_here, j_below, gamma(j_here, masses));
    }
    return result;
}

}  // namespace

JMarch march_j(const SampledPlant& plant, const KMarch& k, double input_delay_s, double state_delay_s, bool surfaces) {
    return with_row_integral(plant, [&]<std::size_t Rank, bool Dense>() {
        return march_j_path<Rank, Dense>(plant, k, input_delay_s, state_delay_s, surfaces);
    });
}

}  // namespace pide::solver::detail
