// pide/kernels/outlet_fir.hpp - the observer-based law as two FIR filters.
//
// The discrete observer and law of pide/kernels/outlet_observer.hpp are linear and time
// invariant in (y, U), and the observer forgets its state in about one time unit (its
// homogeneous part is the discrete error dynamics, nilpotent up to the discretisation
// error). So the law is, to a tolerance,
//
//     U_k = sum_{l<L_y} k_y[l] y_{k-l} + sum_{l<L_u} k_u[l] U_{k-l}
//     U_k = implicit_gain (sum_{l<L_y} k_y[l] y_{k-l} + sum_{1<=l<L_u} k_u[l] U_{k-l}),   implicit_gain = 1/(1 - k_u[0])
//
// k_y[l] = R_l (OutletObserver::advance) after a unit outlet sample at step 0, U = 0;
// k_u[l] = R_l after a unit input at step 0 (U_0 = 1 given, not solved), y = 0, so k_u[0] is
// the law's lag-0 input weight (c_0 for the firmware sampling). The impulse is applied to an
// observer that was at rest at step -1, so the implicit half step into t_0 belongs to the
// response. The y response reaches the discretisation level after 1 + D2; the U response
// after 1 + D1, or, with the held input's jumps tracked (the default), after
// 2 + D1 + D2: a step of U reaches the outlet at D1 + 1, and the observer's delayed
// outlet term uses the outlet's mean across it D2 later. Both are computed up to that
// length plus horizon_extra_s (stopping once the estimate is 1e-17 of its peak) and cut at
// the shortest length L whose dropped tail is small:
//
//     sum_{L <= l < H} |k[l]|  <=  tail_tolerance  sum_{l < L} |k[l]|
//
// (L at least the law's own history, d + 1). The window reports that ratio (dropped_tail).
// The cut is part of the discretisation; check the sampled loop with the chosen tolerance.
// The default 1e-8 gives about 1 + D2 + 1 and 2 + D1 + D2 + 1 for the paper's cases at
// T = 0.01 (394 + 585 taps in case (i), 296 + 588 in case (ii)).
//
// Memory: k_y[L_y] (lags 0..L_y-1 of y), k_u[L_u] (lags 0..L_u-1 of U, k_u[0] implicit);
// a firmware filter keeps rings of L_y outlet samples and L_u - 1 past inputs.
#pragma once

#include <cstddef>
#include <vector>

#include "pide/gains_format.hpp"
#include "pide/kernels/kernel_solution.hpp"
#include "pide/kernels/observer_gain.hpp"
#include "pide/kernels/outlet_observer.hpp"

namespace pide::kernels {

struct FirOptions {
    double tail_tolerance = 1e-8;  ///< sum |dropped| / sum |kept| allowed per filter
    double horizon_extra_s = 4.0;  ///< responses computed this far past their bulk [s]
    ObserverOptions observer;
};

struct FirWindow {
    std::size_t length = 0;     ///< taps, lags 0..length-1
    double window_s = 0.0;      ///< (length - 1) T
    double dropped_tail = 0.0;  ///< sum |k[l]| over the computed lags >= length, over sum |k[l]| kept
    std::size_t computed = 0;   ///< lags computed (the response stops early once the observer is at rest)
    double peak = 0.0;          ///< max |k[l]|
};

struct OutletFir {
    std::vector<double> k_y;    ///< outlet filter, lags 0..L_y-1
    std::vector<double> k_u;    ///< input filter, lags 0..L_u-1, k_u[0] = c_0
    double implicit_gain = 1.0; ///< 1 / (1 - k_u[0])
    FirWindow y_window;
    FirWindow u_window;
    std::size_t observer_grid = 0;  ///< N = 1/T
    double observer_step = 0.0;     ///< T = 1/N [s and unit length]
    std::size_t input_delay_steps = 0;  ///< D1/T
    std::size_t state_delay_steps = 0;  ///< D2/T
    std::size_t observer_rank = 0;      ///< rank of f on the observer grid, 0 = dense
    OutletLawSampling law = OutletLawSampling::hold;

    /// U_k from the histories: outlet[l] = y_{k-l} (l < L_y), input[l] = U_{k-l} for l = 1..L_u-1
    /// (input[0] is not read).
    double control(const double* outlet, const double* input) const;
};

/// Throws std::invalid_argument as OutletObserver does, and for tail_tolerance < 0 or
/// horizon_extra_s < 0.
OutletFir outlet_fir(const KernelSolution& solution, const ObserverGain& gain, double period_s, Quadrature rule,
                     const FirOptions& options = {});

}  // namespace pide::kernels
