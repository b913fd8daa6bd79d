// pide/cli/csv_output.hpp - the CSV files of one run.
//
// trace.csv:  header "t,u_norm,U,u_outlet", one row per controller period:
//             t_k = k T, ||u(., t_k)||_L2, U applied on [t_k, t_k + T), u(1, t_k)
// field.csv:  header "t,x,u", one row per (time, position) of the recorded
//             field, time outermost (u(x,t) on the subsampled grid)
// Numbers are printed with 9 significant digits.
#pragma once

#include <string>

#include "pide/sim/run_types.hpp"

namespace pide::cli {

std::string trace_csv(const pide::sim::RunResult& result);
std::string field_csv(const pide::sim::Field& field);

}  // namespace pide::cli
