// pide/solver/outlet_fir.hpp - the observer-based law as two FIR filters.
//
// The discrete observer and law of pide/solver/outlet_observer.hpp are linear and time
// invariant in (z, U), z_k = y_k - (U_{k-N_o} - U_{k-N_o-1})/2 the jump-corrected outlet sample
// (N_o = N + d1, the mean of the two sides of the outlet's jump at t_k; raw y_k with
// ObserverOptions::outlet = raw), and the observer forgets its state in about one time unit
// (its homogeneous part is the discrete error dynamics, nilpotent up to the discretisation
// error). So the law is, to a tolerance,
//
//     U_k = sum_{l<L_y} k_y[l] z_{k-l} + sum_{l<L_u} k_u[l] U_{k-l}
//     U_k = implicit_gain (sum_{l<L_y} k_y[l] z_{k-l} + sum_{1<=l<L_u} k_u[l] U_{k-l}),   implicit_gain = 1/(1 - k_u[0])
//
// k_y[l] = R_l (OutletObserver::advance) after a unit outlet sample at step 0, U = 0;
// k_u[l] = R_l after a unit input at step 0 (U_0 = 1 given, not solved), z = 0, so k_u[0] is
// the law's lag-0 input weight (c_0 for the firmware sampling). The impulse is applied to an
// observer that was at rest at step -1, so the implicit half step into t_0 belongs to the
// response. The firmware forms z_k from the sample and its input ring (outlet_jump_lag = M
// < L_u - 1), so its outlet ring holds z.
//
// The bulk of each response is where the continuous observer puts it (the observer forgets
// its state one time unit after a source acts):
//
//     k_y   lags 0 .. N + d2            the injection at lag 0 and the delayed outlet at lag d2
//     k_u   lags 0 .. 2N + d1 + 1       (z, U), jumps tracked (the default): the inlet at d1,
//                                       the jump along its characteristic (a source at every
//                                       node, until d1 + N + 1), and the injection's
//                                       y_k = z_k + (U_{k-N_o} - U_{k-N_o-1})/2 (until N_o + 1 + N)
//           lags 0 .. 2N + d1 + d2      (y, U): also the outlet's jump, which the observer's
//                                       delayed outlet reads at lag d1 + N + d2 (remembered N
//                                       steps) and the law's outlet history up to it
//           lags 0 .. N + d1            without jump tracking
//
// (with z but the law on the newer side at lag d2, law_on_outlet_means = false, k_u also
// reaches lag N + d1 + d2 + 1.) Past the bulk the response is the discrete observer's
// departure from nilpotency, O(T^2) (the sum of |k_y| past 1 + D2 is 5.0e-5, 1.3e-5, 3.2e-6
// of the kept sum at T = 0.02, 0.01, 0.005 in the paper's case (i); that of k_u about 4e-9
// at T = 0.01). Both responses are computed to their bulk plus horizon_extra_s (stopping
// once the estimate is 1e-17 of its peak) and cut at the shortest length L >= bulk whose
// dropped tail is small:
//
//     sum_{L <= l < H} |k[l]|  <=  tail_tolerance  sum_{l < L} |k[l]|
//
// The window reports that ratio (dropped_tail). The default 1e-4 cuts at the bulk for the
// paper's cases at T <= 0.02: 301 + 302 taps in case (i), 201 + 402 in case (ii) at
// T = 0.01; the step's taps L_y + L_u - 1 = (1 + D2)/T + (2 + D1)/T + 2 stay within
// (2 + D2)/T + (2 + D1)/T when T <= 1/2. In (y, U) the part of k_u past 2 + D1 (the outlet's jumps) is small but not a
// tail: cut there, the sampled loop's residual after t_F grows again, to 4.9e-3 (i) and
// 1.8e-2 (ii) of the peak (tests/host_sim/outlet_header_loop_test.cpp); in (z, U) it is not there.
//
// Memory: k_y[L_y] (lags 0..L_y-1 of z), k_u[L_u] (lags 0..L_u-1 of U, k_u[0] implicit);
// a firmware filter keeps rings of L_y outlet values z and L_u - 1 past inputs.
#pragma once

#include <cstddef>
#include <vector>

#include "pide/gains_format.hpp"
#include "pide/solver/kernel_solution.hpp"
#include "pide/solver/observer_gain.hpp"
#include "pide/solver/outlet_observer.hpp"

namespace pide::solver {

struct FirOptions {
    double tail_tolerance = 1e-4;  ///< past the bulk: sum |dropped| / sum |kept| allowed per filter
    double horizon_extra_s = 4.0;  ///< responses computed this far past their bulk [s]
    ObserverOptions observer;
};

struct FirWindow {
    std::size_t length = 0;     ///< taps, lags 0..length-1
    std::size_t bulk = 0;       ///< taps of the bulk (the header comment), the shortest cut
    double window_s = 0.0;      ///< (length - 1) T
    double dropped_tail = 0.0;  ///< sum |k[l]| over the computed lags >= length, over sum |k[l]| kept
    std::size_t computed = 0;   ///< lags computed (the response stops early once the observer is at rest)
    double peak = 0.0;          ///< max |k[l]|
};

struct OutletFir {
    std::vector<double> k_y;     ///< outlet filter, lags 0..L_y-1
    std::vector<double> k_u;     ///< input filter, lags 0..L_u-1, k_u[0] = c_0
    double implicit_gain = 1.0;  ///< 1 / (1 - k_u[0])
    FirWindow y_window;
    FirWindow u_window;
    std::size_t observer_grid = 0;      ///< N = 1/T
    double observer_step = 0.0;         ///< T = 1/N [s and unit length]
    std::size_t input_delay_steps = 0;  ///< D1/T
    std::size_t state_delay_steps = 0;  ///< D2/T
    std::size_t observer_rank = 0;      ///< rank of f on the observer grid, 0 = dense
    OutletLawSampling law = OutletLawSampling::hold;
    std::size_t outlet_jump_lag = 0;  ///< N_o = N + d1 when k_y weighs z (jump-corrected), 0 when it weighs y

    /// What the outlet history holds for the sample y_k: z_k = y_k - (input[M] - input[M+1])/2,
    /// input[l] = U_{k-l} (or y_k when outlet_jump_lag is 0).
    double outlet_coordinate(double outlet_sample, const double* input) const;
    /// U_k from the histories: outlet[l] = z_{k-l} (y_{k-l} in raw coordinates), l < L_y;
    /// input[l] = U_{k-l} for l = 1..L_u-1 (input[0] is not read).
    double control(const double* outlet, const double* input) const;
};

/// The lengths outlet_fir can give without solving anything: y_min, u_min the bulks (the
/// shortest cut), y_max, u_max the computed horizons (the longest).
struct FirLengthBounds {
    std::size_t y_min = 0, y_max = 0;
    std::size_t u_min = 0, u_max = 0;
};

/// Throws std::invalid_argument when 1/T, D1/T or D2/T is not a whole number >= 1, or for
/// the options outlet_fir refuses.
FirLengthBounds outlet_fir_length_bounds(double period_s, double input_delay_s, double state_delay_s,
                                         const FirOptions& options = {});

/// Throws std::invalid_argument as OutletObserver does, and for tail_tolerance < 0 or
/// horizon_extra_s < 0.
OutletFir outlet_fir(const KernelSolution& solution, const ObserverGain& gain, double period_s, Quadrature rule,
                     const FirOptions& options = {});

}  // namespace pide::solver
