// pide/sim/verify.hpp - the sampled closed loop's growth per unit time (docs/numerics.md section 4).
//
// Power iteration on the simulation: start from random u0 and random input and
// outlet histories, run the loop (plant + firmware controller exactly as it
// computes), and every W = renormalise_every_s read the loop state norm
//
//     E(t) = ||u(.,t)||^2 + \int_{t-D2}^t u(1,s)^2 ds + \int_{t-D1}^t U(s)^2 ds
//
// The window growth is (E(t)/E(t-W))^(1/(2W)); the renormalisation is kept in
// the log domain (the state is never rescaled, so the controller's internal
// histories stay untouched), and the run stops early once the norm has moved
// by 1e30 either way. The estimate is the mean growth over the second half of
// the completed windows: it converges to the spectral radius per unit time.
// accepted = growth <= 1 - margin.
#pragma once

#include "pide/gains/config.hpp"
#include "pide/runtime_controller.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace pide::sim {

struct VerifySettings {
    double horizon_s = 60.0;
    double renormalise_every_s = 5.0;
    std::uint64_t seed = 1;
    double margin = 0.05;                   ///< accept when growth <= 1 - margin
    std::optional<std::size_t> plant_grid;  ///< default: default_plant_grid()
    std::optional<double> d1_true_s, d2_true_s;  ///< plant delays; default: the controller's
};

struct VerifyResult {
    double growth_per_unit_time = 0.0;  ///< spectral radius per unit time (estimate)
    bool accepted = false;
    std::vector<double> window_growth;  ///< per completed window, per unit time
    double simulated_s = 0.0;           ///< horizon actually run
    std::size_t plant_grid = 0;
};

VerifyResult verify(const pide::gains::Config& config, const VerifySettings& settings);

/// The same with controller parameters already built (runtime_parameters(config)).
VerifyResult verify(const pide::gains::Config& config, const pide::RuntimeParameters& parameters,
                    const VerifySettings& settings);

}  // namespace pide::sim
