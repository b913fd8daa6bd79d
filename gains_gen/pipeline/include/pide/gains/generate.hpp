// pide/gains/generate.hpp - configuration -> kernels -> controller tables.
//
//     solve = pide::kernels::solve_auto(config.plant(), {grid, tolerance, max_grid})
//     tables = pide::kernels::sample_tables(solve.solution, T, M, R)
//
// with R = config.reconstruction_factor(). The header's settings and every
// table length come from the contract (pide/gains_format.hpp):
// gains_settings(config) -> pide::law_shape -> pide::table_lengths. With
// config.source_correction_active(), correction holds
// pide::gains::build_source_correction of the law shape, c, f and j1 as the
// header stores it (rounded to the header's scalar); otherwise both tables are
// empty.
#pragma once

#include <stdexcept>
#include <vector>

#include "pide/gains/config.hpp"
#include "pide/kernels.hpp"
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

struct Generated {
    Config config;
    pide::kernels::AutoSolve solve;
    pide::kernels::ControllerTables tables;
    pide::gains::SourceCorrectionTables correction;
    OutletFilter filter;  ///< outlet feedback only

    /// The header's tables in pide::kGainsTables order.
    const std::vector<double>& table(pide::GainsTable t) const;
};

/// The header's settings of a configuration (its scalar constants).
pide::GainsSettings gains_settings(const Config& config);

/// The firmware's law shape of a configuration: pide::law_shape(gains_settings(config)).
pide::LawShape law_shape(const Config& config);

/// Throws NumericalError; ConfigError (naming the key) when c or f is not
/// finite at a point the kernel solver samples.
Generated generate(const Config& config);

}  // namespace pide::gains
