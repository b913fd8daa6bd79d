// pide/gains/generate.hpp - configuration -> kernels -> controller tables.
//
//     solve = pide::kernels::solve_auto(config.plant(), {grid, tolerance, max_grid})
//     tables = pide::kernels::sample_tables(solve.solution, T, M, R)
//
// with R = config.reconstruction_factor(). The table lengths are checked
// against pide::layout: j1 has (M-1)R + 1 entries, g1 and j0 have
// delay_grid(D2, T).node_count and delay_grid(D1, T).node_count. With
// config.source_correction_active(), correction holds the firmware's
// pide::build_source_correction of the law shape, c, f and j1 as the header
// stores it (rounded to the header's scalar); otherwise both tables are empty.
#pragma once

#include <stdexcept>

#include "pide/gains/config.hpp"
#include "pide/kernels.hpp"
#include "pide/source_correction.hpp"

namespace pide::gains {

/// A kernel that is not finite, a value that overflows the header's scalar,
/// or an automatic grid that cannot reach the requested tolerance.
class NumericalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Generated {
    Config config;
    pide::kernels::AutoSolve solve;
    pide::kernels::ControllerTables tables;
    pide::SourceCorrectionTables correction;
};

/// The firmware's law shape of a configuration (pide::make_law_shape).
pide::LawShape law_shape(const Config& config);

/// Throws NumericalError; ConfigError (naming the key) when c or f is not
/// finite at a point the kernel solver samples.
Generated generate(const Config& config);

}  // namespace pide::gains
