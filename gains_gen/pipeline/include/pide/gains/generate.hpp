// pide/gains/generate.hpp - configuration -> kernels -> controller tables.
//
//     solve = pide::solver::solve_auto(config.plant(), {grid, tolerance, max_grid})
//     tables = pide::solver::sample_tables(solve.solution, T, M, R)
//
// with R = config.reconstruction_factor(). The header's settings and every
// table length come from the contract (pide/gains_format.hpp):
// gains_settings(config) -> pide::law_shape -> pide::table_lengths. With
// config.source_correction_active(), correction holds
// pide::gains::build_source_correction of the law shape, c, f and j1 as the
// header stores it (rounded to the header's scalar), and with hold_midpoint
// (state feedback, the default) pide::gains::add_hold_midpoint is added to the
// same tables; without either both tables are empty.
//
// Outlet feedback (config.feedback == outlet) solves the same kernels, then the
// observer gain P on outlet_gain_grid(N) (N = 1/T) and the two filters of
// pide::solver::outlet_fir with the law's quadrature and config.filter_tolerance:
//
//     gain   = pide::solver::solve_observer_gain(config.plant(), outlet_gain_grid(N))
//     fir    = pide::solver::outlet_fir(solve.solution, gain, T, quadrature, {filter_tolerance})
//     filter = {fir.k_y, fir.k_u}
//
// With history_sums = auto (the default) or exponential, history holds the fit
// of the outlet and input coefficient arrays and their encoded words (none when
// auto keeps no segment; pide/gains/history_sums.hpp), whose lengths
// gains_settings(generated) carries.
//
// The kernel and correction tables are then empty, and the filter lengths are
// known only now: gains_settings(generated) carries them, gains_settings(config)
// has them 0. generate() checks the filters against max_table_bytes
// (check_table_budget(generated), pide/gains/table_budget.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <vector>

#include "pide/gains/config.hpp"
#include "pide/gains/history_sums.hpp"
#include "pide/solver.hpp"
#include "pide/gains/hold_midpoint.hpp"
#include "pide/gains/source_correction.hpp"
#include "pide/gains_format.hpp"

namespace pide::gains {

/// A kernel that is not finite, a value that overflows the header's scalar,
/// an automatic grid that cannot reach the requested tolerance, or a header
/// that would break a rule of pide::check_gains() (e.g. 1 - c_0 == 0).
class NumericalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The observer plus the law as two FIR filters (outlet feedback; empty for state feedback).
struct OutletFilter {
    std::vector<double> k_y;  ///< weights of y(t - l T), l = 0..L_y-1
    std::vector<double> k_u;  ///< weights of U(t - l T), l = 0..L_u-1 (k_u[0]: the implicit term)
};

/// How the outlet filters were made (outlet feedback only).
struct OutletDesign {
    pide::solver::ObserverGain gain;             ///< P and p = -P(., 1) on gain.grid() intervals
    pide::solver::FirWindow y_window, u_window;  ///< the cut of k_y and k_u
    std::size_t observer_grid = 0;               ///< N = 1/T, the observer's intervals
    std::size_t observer_rank = 0;               ///< rank of f on the observer grid, 0 = dense
    std::size_t outlet_jump_lag = 0;             ///< N_o = N + D1/T: k_y weighs y_k - (U_{k-N_o} - U_{k-N_o-1})/2
    double seconds = 0.0;                        ///< wall time of the gain and the filters
};

/// The grid of the observer gain P for observer grid N: 4N, or the largest multiple of N up to
/// 4096 intervals, at least N. On a multiple of N the observer reads p at nodes; 4N makes the
/// gain's error 16 times smaller than the observer's own (O(T^2) both). The sampled loop hardly
/// tells them apart: at T = 0.01 the paper's cases have the same residual after t_F (3 digits)
/// with the gain on N, 2N, 4N and 8N.
std::size_t outlet_gain_grid(std::size_t observer_grid);

struct Generated {
    Config config;
    pide::solver::AutoSolve solve;
    pide::solver::ControllerTables tables;
    pide::gains::SourceCorrectionTables correction;
    OutletFilter filter;                 ///< outlet feedback only
    std::optional<OutletDesign> outlet;  ///< outlet feedback only
    HistorySumsDesign history;           ///< history_sums = auto or exponential (else empty)

    /// The header's tables in pide::kGainsTables order.
    const std::vector<double>& table(pide::GainsTable t) const;
};

/// The header's settings of a configuration (its scalar constants); for outlet
/// feedback without the filter lengths, which only generate() knows.
pide::GainsSettings gains_settings(const Config& config);
/// The header's settings of a generation: gains_settings(config) with the filter lengths.
pide::GainsSettings gains_settings(const Generated& generated);

/// The firmware's law shape of a configuration: pide::law_shape(gains_settings(config)).
pide::LawShape law_shape(const Config& config);
/// The firmware's law shape of a generation (the one for outlet feedback).
pide::LawShape law_shape(const Generated& generated);

/// A table's values as the header stores them (rounded to the header's scalar).
std::vector<double> as_stored(const Config& config, const std::vector<double>& table);

/// Throws NumericalError; ConfigError (naming the key) when c or f is not
/// finite at a point the kernel solver samples. Without surfaces the solution
/// keeps only what the header needs (no K.csv, J.csv or surface plots).
Generated generate(const Config& config, bool surfaces = true);

}  // namespace pide::gains
