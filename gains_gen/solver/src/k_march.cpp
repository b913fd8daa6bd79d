#include <utility>

#include "kink_quadrature.hpp"
#include "marching.hpp"
#include "pide/solver/packed_triangle.hpp"
#include "uniform_interpolation.hpp"

namespace pide::solver::detail {
namespace {

constexpr double kNodeSlack = 1e-9;  // [cells] a point this close past the last node is on it

// K(x_i, 1) = Fb(x_i + D2)/D2 from rows >= i, with Fb(x_i) = alpha + beta K(x_i, 1)
// (stored into f_boundary[i]); `partial` = \int_{x_i}^1 K(x_i,y) c(y) dy without y = 1.
double delayed_inflow(const SampledPlant& plant, std::size_t i, double partial, double state_delay_s,
                      std::vector<double>& f_boundary) {
    const std::size_t n = plant.grid;
    const double* c = plant.c_nodes.data();
    const double end_weight = 0.5 * plant.step * c[n];
    const double alpha = state_delay_s * (partial - c[i]);
    const double beta = state_delay_s * end_weight;
    const double target = static_cast<double>(i) + state_delay_s * static_cast<double>(n);
    double inflow_value = 0.0;
    if (target <= static_cast<double>(n) + kNodeSlack) {
        const Stencil stencil = lagrange_stencil(target, i, n);
        double known = 0.0;
        double own_weight = 0.0;
        for (std::size_t k = 0; k < stencil.count; ++k) {
            const std::size_t node = stencil.first + k;
            if (node == i)
                own_weight = stencil.weight[k];
            else
                known += stencil.weight[k] * f_boundary[node];
        }
        inflow_value = (known + own_weight * alpha) / (state_delay_s - own_weight * beta);
    }
    f_boundary[i] = alpha + beta * inflow_value;
    return inflow_value;
}

// K(x,1) = Fb(x + D2)/D2 vanishes beyond x = 1 - D2, so for D2 < 1 row x_i has a
// kink at y = x_i + D2 (kink_lines.hpp): its integrals carry the kink mass of
// kink_quadrature.hpp, with [K_y] from row i+1 (kink one cell further right).

template <std::size_t Rank, bool Dense>
KMarch march_k_path(const SampledPlant& plant, KInflow inflow, double state_delay_s, bool surfaces) {
    using Integral = RowIntegral<Rank, Dense>;
    const std::size_t n = plant.grid;
    const std::size_t nodes = n + 1;
    const double h = plant.step;
    const double* c = plant.c_nodes.data();
    KMarch result;
    // Without surfaces two rows of N+1 values take turns (row i at [(i % 2)(N+1)]).
    const PackedTriangle triangle{n};
    std::vector<double> table(surfaces ? triangle.size() : 2 * nodes, 0.0);
    auto row_at = [&](std::size_t i) { return table.data() + (surfaces ? triangle.row_offset(i) : (i % 2) * nodes); };
    result.f_boundary.assign(nodes, 0.0);
    std::vector<double> source_below(nodes, 0.0);  // S(i+1, j)
    std::vector<double> source_here(nodes, 0.0);   // S(i, j)

    // Row x = 1: only the inflow node; the integrals have zero length.
    const double corner = inflow == KInflow::nominal ? -c[n] : 0.0;
    row_at(n)[0] = corner;
    source_below[n] = Integral(plant, nullptr, n).f_at(n, n);
    if (inflow == KInflow::delayed) result.f_boundary[n] = -state_delay_s * c[n];

    const double delay_cells = state_delay_s * static_cast<double>(n);
    for (std::size_t i = n; i-- > 0;) {
        double* row = row_at(i);  // row[j - i] = K(x_i, y_j)
        const double* row_below = row_at(i + 1);
        Integral integral(plant, row, i);
        KinkList kink_here;
        KinkList kink_below;
        if (inflow == KInflow::delayed && static_cast<double>(i) + delay_cells < static_cast<double>(n)) {
            kink_here.add(static_cast<double>(i) + delay_cells);
            kink_below.add(static_cast<double>(i + 1) + delay_cells);
        }
        const KinkMasses masses = kink_masses(
            KinkedRow{.kinks = kink_here, .lo = i, .hi = n},
            SlopeSource{.values = row_below, .row = {.kinks = kink_below, .lo = i + 1, .hi = n}, .shift = 1.0}, h);
        if (i == 0) result.row0_masses = masses;
        for (std::size_t j = i; j < n; ++j) {
            auto f_column = [&](std::size_t m) { return integral.f_at(m, j); };
            const double explicit_part = integral.explicit_part(j) + masses.sum_below(j, f_column);
            const double diagonal = integral.diagonal(j);
            const double f_ij = integral.f_at(i, j);
            const double scale = j == i ? 1.0 : plant.implicit_inverse[j];  // 1/(1 - h diagonal/2)
            const double value = (row_below[j - i] - 0.5 * h * (f_ij - explicit_part + source_below[j + 1])) * scale;
            row[j - i] = value;
            integral.commit(j, value);
            source_here[j] = f_ij - (explicit_part + diagonal * value);
        }

        // \int_{x_i}^1 K(x_i,y) c(y) dy without the node y = 1.
        auto c_at = [c](std::size_t m) { return c[m]; };
        const double partial =
            h * (0.5 * row[0] * c[i] + dot(row + 1, c + i + 1, n - i - 1)) + masses.sum_below(n, c_at);
        const double inflow_value = inflow == KInflow::nominal
                                        ? (partial - c[i]) / (1.0 - 0.5 * h * c[n])
                                        : delayed_inflow(plant, i, partial, state_delay_s, result.f_boundary);
        auto f_end = [&](std::size_t m) { return integral.f_at(m, n); };
        const double explicit_end = integral.explicit_part(n) + masses.sum_below(n, f_end);
        row[n - i] = inflow_value;
        source_here[n] = integral.f_at(i, n) - (explicit_end + integral.diagonal(n) * inflow_value);
        std::swap(source_below, source_here);
    }
    if (!surfaces) table.resize(nodes);  // row 0
    result.k_table = std::move(table);
    return result;
}

}  // namespace

KMarch march_k(const SampledPlant& plant, KInflow inflow, double state_delay_s, bool surfaces) {
    return with_row_integral(plant, [&]<std::size_t Rank, bool Dense>() {
        return march_k_path<Rank, Dense>(plant, inflow, state_delay_s, surfaces);
    });
}

double trapezoid_with_c(const SampledPlant& plant, const double* row) {
    const std::size_t n = plant.grid;
    const double* c = plant.c_nodes.data();
    return plant.step * (0.5 * row[0] * c[0] + dot(row + 1, c + 1, n - 1) + 0.5 * row[n] * c[n]);
}

}  // namespace pide::solver::detail
