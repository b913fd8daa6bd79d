// pide/sim/sweep.hpp - robustness map: the loop's growth per unit time (verify's
// power iteration) over a grid of delay mismatches and controller periods.
//
//     for T in periods (tables solved once per T), for e1 in d1_offsets, for e2 in d2_offsets:
//         plant delays D1 + e1, D2 + e2; controller designed for D1, D2 at period T
//
// points are in that loop order (period slowest, d2 offset fastest).
#pragma once

#include "pide/gains/config.hpp"
#include "pide/sim/verify.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace pide::sim {

struct SweepSettings {
    std::vector<double> d1_offsets_s{0.0};
    std::vector<double> d2_offsets_s{0.0};
    std::vector<double> periods_s;  ///< empty: the configuration's period
    std::optional<double> t_end_s;  ///< power-iteration horizon per point; default: verify's
    std::uint64_t seed = 1;
};

struct SweepPoint {
    double period_s = 0.0;
    double d1_offset_s = 0.0;
    double d2_offset_s = 0.0;
    double growth_per_unit_time = 0.0;
    Verdict verdict = Verdict::inconclusive;  ///< as verify
};

struct SweepResult {
    std::vector<SweepPoint> points;
    bool saturation_removed = false;  ///< as VerifyResult: the linear loop was verified
};

/// Throws std::invalid_argument when a true delay would be <= 0 or the horizon is below
/// verify's minimum at a period.
SweepResult sweep(const pide::gains::Config& config, const SweepSettings& settings);

}  // namespace pide::sim
