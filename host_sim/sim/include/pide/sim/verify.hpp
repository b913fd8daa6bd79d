// pide/sim/verify.hpp - the sampled closed loop's growth per unit time (docs/numerics.md section 4).
//
// Power iteration on the simulation: start from random u0 and random input and
// outlet histories, run the loop (plant + firmware controller exactly as it
// computes), and at the sample instants t_m = m P T (P = round(W/T) periods per
// window) read the loop state norm
//
//     E(t) = ||u(.,t)||^2 + \int_{t-D2}^t u(1,s)^2 ds + \int_{t-D1}^t U(s)^2 ds
//
// (the integrals reach into the initial histories while t < D). The window growth
// is g_m = (E(t_m)/E(t_{m-1}))^(1 / (2 (t_m - t_{m-1}))); the state is never
// rescaled (the log domain keeps it representable). The estimate is the mean
// growth over the second half of the windows:
//
//     g = (E(t_last)/E(t_half))^(1 / (2 (t_last - t_half)))
//
// and g_tail, the same over the last max(kAgreeingWindows, windows/4) windows (a
// mean over several windows: the window growths of a complex dominant pair
// oscillate). Verdict:
//   accepted      g <= 1 - margin and |g_tail/g - 1| <= tolerance; or sqrt(E) fell by
//                 1e30 or to 0; or ((1 - margin) / max(g, g_tail))^t_tail >= 1e12, t_tail
//                 the start of the tail: the loop decays so much faster than the limit
//                 that a mode at the limit, 1e-12 of the random data, would lead by then
//   rejected      g > 1 - margin and |g_tail/g - 1| <= tolerance; or sqrt(E) grew by 1e30
//   inconclusive  otherwise: the power iteration has not converged over the horizon
// The horizon must be at least minimum_horizon_s = max(3 t_F, kMinWindows W).
// A configured saturation is not applied: growth per unit time is a property of
// the linear loop (the saturated loop is nonlinear, its growth depends on the size
// of the data, and from random data of unit size its input sits at the limits,
// whatever the law), so verify runs the controller with saturation_enabled = false
// and says so (saturation_removed). The saturated loop is the same loop while U
// stays within [lo, hi].
#pragma once

#include "pide/gains/config.hpp"
#include "pide/runtime_controller.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pide::sim {

inline constexpr std::size_t kMinWindows = 8;
inline constexpr std::size_t kAgreeingWindows = 3;

struct VerifySettings {
    std::optional<double> horizon_s;  ///< default: max(60, minimum_horizon_s)
    double window_s = 5.0;            ///< W, rounded to whole periods
    double tolerance = 0.03;          ///< agreement of g_tail with g (relative)
    std::uint64_t seed = 1;
    double margin = 0.05;                        ///< accept when growth <= 1 - margin
    std::optional<std::size_t> plant_grid;       ///< default: default_plant_grid()
    std::optional<double> d1_true_s, d2_true_s;  ///< plant delays; default: the controller's
};

enum class Verdict { accepted, rejected, inconclusive };

struct VerifyResult {
    double growth_per_unit_time = 0.0;  ///< spectral radius per unit time (estimate)
    Verdict verdict = Verdict::inconclusive;
    bool accepted = false;              ///< verdict == accepted
    std::string reason;                 ///< why the verdict, one line
    std::vector<double> window_growth;  ///< per completed window, per unit time
    double window_s = 0.0;              ///< W actually used (whole periods)
    double simulated_s = 0.0;           ///< horizon actually run
    std::size_t plant_grid = 0;
    bool plant_period_on_grid = true;  ///< false: samples at the nearest plant step
    bool saturation_removed = false;   ///< the parameters had a saturation; the linear loop was verified
};

/// max(3 t_F, kMinWindows W), t_F = 1 + D1 + D2 of config.
double minimum_horizon_s(const pide::gains::Config& config, const VerifySettings& settings);

/// Throws std::invalid_argument (message naming the horizon) when the horizon is below the minimum.
VerifyResult verify(const pide::gains::Config& config, const VerifySettings& settings);

/// The same with controller parameters already built (runtime_parameters(config)).
VerifyResult verify(const pide::gains::Config& config, const pide::RuntimeParameters& parameters,
                    const VerifySettings& settings);

std::string verdict_name(Verdict verdict);

}  // namespace pide::sim
