#include "pide/solver/tables.hpp"

#include <algorithm>
#include <stdexcept>

#include "pide/layout.hpp"

namespace pide::solver {

ControllerTables sample_tables(const KernelSolution& solution, double period_s, std::size_t sensor_count,
                               std::size_t reconstruction_factor) {
    if (!(period_s > 0.0)) throw std::invalid_argument("pide::solver::sample_tables: period must be > 0");
    if (sensor_count < 2) throw std::invalid_argument("pide::solver::sample_tables: need at least 2 sensors");
    if (reconstruction_factor < 1)
        throw std::invalid_argument("pide::solver::sample_tables: reconstruction factor must be >= 1");

    ControllerTables tables;
    const std::size_t spatial_nodes = layout::spatial_node_count(sensor_count, reconstruction_factor);
    tables.j1.resize(spatial_nodes);
    for (std::size_t i = 0; i < spatial_nodes; ++i)
        tables.j1[i] = solution.j1(layout::spatial_node_position(i, sensor_count, reconstruction_factor));

    const double d2 = solution.state_delay_s();
    const layout::DelayGrid outlet = layout::delay_grid(d2, period_s);
    tables.g1.resize(outlet.node_count);
    for (std::size_t m = 0; m < outlet.node_count; ++m)
        tables.g1[m] = solution.g1(std::max(0.0, 1.0 - layout::lag_s(m, outlet, period_s) / d2));

    const double d1 = solution.input_delay_s();
    const layout::DelayGrid input = layout::delay_grid(d1, period_s);
    tables.j0.resize(input.node_count);
    for (std::size_t m = 0; m < input.node_count; ++m)
        tables.j0[m] = solution.j0(std::min(1.0, layout::lag_s(m, input, period_s) / d1));
    return tables;
}

}  // namespace pide::solver
