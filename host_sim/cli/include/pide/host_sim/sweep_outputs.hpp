// pide/host_sim/sweep_outputs.hpp - what --sweep writes.
//
// sweep.csv: header "period,d1_offset,d2_offset,growth_per_unit_time,accepted,conclusive",
//            one row per point in the sweep's order (period slowest); accepted and
//            conclusive 1/0 (pide::sim::Verdict: accepted 1 1, rejected 0 1, inconclusive 0 0).
// A heatmap per period: growth per unit time over (d1 offset across, d2 offset
// up), crosses on the points above 1 - margin, the count of inconclusive points
// and, when the configuration has a saturation, "linear loop (saturation not
// applied)" in the title. One
// period: sweep.svg; several: sweep_1.svg, sweep_2.svg, ... in --periods order.
#pragma once

#include <string>
#include <vector>

#include "pide/sim/sweep.hpp"

namespace pide::host_sim {

std::string sweep_csv(const pide::sim::SweepResult& result);

struct SweepPlot {
    std::string file;
    double period_s;
    std::string svg;
};

/// accept_below: 1 - margin of the verification.
std::vector<SweepPlot> sweep_plots(const pide::sim::SweepResult& result, const std::string& config_name,
                                   double accept_below);

}  // namespace pide::host_sim
