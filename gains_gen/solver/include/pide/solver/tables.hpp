// pide/solver/tables.hpp - the three controller tables at the nodes of pide::layout.
//
//     j1[i] = J(1, y_i)                y_i = layout::spatial_node_position(i, M, R), i = 0..(M-1)R
//     g1[m] = G(1, 1 - lag_m/D2)       lag_m = layout::lag_s(m, delay_grid(D2, T), T)
//     j0[m] = J(lag_m/D1, 0)           lag_m = layout::lag_s(m, delay_grid(D1, T), T)
//
// Raw kernel values; quadrature weights are applied by the firmware.
#pragma once

#include <cstddef>
#include <vector>

#include "pide/solver/kernel_solution.hpp"

namespace pide::solver {

struct ControllerTables {
    std::vector<double> j1;  ///< spatial_node_count(M, R) values
    std::vector<double> g1;  ///< delay_grid(D2, T).node_count values
    std::vector<double> j0;  ///< delay_grid(D1, T).node_count values
};

/// Throws std::invalid_argument for period_s <= 0, sensor_count < 2 or reconstruction_factor < 1.
ControllerTables sample_tables(const KernelSolution& solution, double period_s, std::size_t sensor_count,
                               std::size_t reconstruction_factor);

}  // namespace pide::solver
