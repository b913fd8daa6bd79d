// Helpers shared by the host_sim loop tests: configuration paths and trace look-ups.
#pragma once

#include "pide/gains/config.hpp"
#include "pide/sim/run_types.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pide::sim::test {

/// A configuration under tests/host_sim/configs/.
inline pide::gains::Config test_config(const std::string& name) {
    return pide::gains::load_config(std::string(PIDE_SIM_TEST_CONFIG_DIR) + "/" + name);
}

/// A configuration under the repository's configs/.
inline pide::gains::Config paper_config(const std::string& name) {
    return pide::gains::load_config(std::string(PIDE_SIM_PAPER_CONFIG_DIR) + "/" + name);
}

/// ||u|| at the trace row whose time is t_s (within half a period).
inline double norm_at(const RunResult& result, double t_s) {
    for (const TraceRow& row : result.trace) {
        const double half_period = result.trace.size() > 1 ? 0.5 * (result.trace[1].t_s - result.trace[0].t_s) : 0.0;
        if (std::fabs(row.t_s - t_s) <= half_period + 1e-12) return row.u_norm;
    }
    throw std::out_of_range("no trace row at t = " + std::to_string(t_s));
}

/// max ||u|| over the trace rows with t >= from_s.
inline double max_norm_from(const RunResult& result, double from_s) {
    double largest = 0.0;
    for (const TraceRow& row : result.trace)
        if (row.t_s >= from_s - 1e-12) largest = std::fmax(largest, row.u_norm);
    return largest;
}

}  // namespace pide::sim::test
