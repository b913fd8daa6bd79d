// pide/host_sim/csv_output.hpp - the CSV files of one run.
//
// trace.csv:  header "t,u_norm,U,u_outlet,status,bad_samples[,e_norm]", one row per controller period:
//             t_k = k T, ||u(., t_k)||_L2, U applied on [t_k, t_k + T), u(1, t_k) of the plant,
//             the controller's StepStatus flags (pide/status.hpp; 0 without a controller) and
//             the samples it refused in that step (integers); for outlet feedback (a
//             reference observer ran, RunResult::has_observer_error) a last column
//             e_norm = ||u(., t_k) - uh(., t_k)||_L2 of the explicit observer
//             (pide/sim/reference_observer.hpp); other runs have no e_norm column
// field.csv:  header "t,x,u", one row per (time, position) of the recorded
//             field, time outermost (u(x,t) on the subsampled grid)
// field_matrix.csv: the same field as a matrix: a header "t,x_0,...,x_{n-1}" (the
//             positions), then one row per time "t,u(x_0,t),...,u(x_{n-1},t)"
// Other numbers are printed with 9 significant digits.
#pragma once

#include <string>

#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

std::string trace_csv(const pide::sim::RunResult& result);
std::string field_csv(const pide::sim::Field& field);
std::string field_matrix_csv(const pide::sim::Field& field);

}  // namespace pide::host_sim
