// pide/gains/table_budget.hpp - the bytes of a header's gain tables, known from
// the configuration alone (no kernel solve), and the max_table_bytes budget.
//
//     entries = sum of pide::table_lengths(gains_settings(config)) over pide::kGainsTables
//     bytes   = entries * sizeof(Scalar)          Scalar = float (4) or double (8)
//
// These are the lengths header_text() emits (one definition, the contract in
// pide/gains_format.hpp). A period far below the sensor spacing or the
// delays makes R and D/T huge; above kCountableEntries (a bound computed in
// double) the lengths are not counted, since the casts would overflow: such
// tables are far above the largest accepted budget (kLargestMaxTableBytes).
//
// Outlet feedback: the filter lengths are known only after the filters are
// computed (pide/solver/outlet_fir.hpp). Before, they are bounded by
// pide::solver::outlet_fir_length_bounds: at least the bulk (N + d2 + 1 taps of
// k_y, 2N + d1 + d2 + 1 of k_u) and at most the computed horizon (the bulk plus
// FirOptions::horizon_extra_s). check_table_budget(config) refuses when even the
// bulk is over the budget (nothing is solved); generate() then checks the actual
// filters (check_table_budget(generated)). Refusing on the upper bound instead
// would refuse filters that fit.
#pragma once

#include <cstddef>
#include <optional>

#include "pide/gains/config.hpp"
#include "pide/gains_format.hpp"

namespace pide::gains {

inline constexpr double kCountableEntries = 1e15;

struct TableSizes {
    pide::TableLengths lengths;    ///< entries of each table
    std::size_t scalar_bytes = 0;  ///< sizeof(float) or sizeof(double)
    bool exact = true;             ///< false: outlet feedback before the filters, an upper bound

    std::size_t entries() const { return lengths.total(); }
    std::size_t bytes() const { return entries() * scalar_bytes; }
};

struct Generated;

/// The table lengths of config's header; nullopt above kCountableEntries. For
/// outlet feedback the largest the filters can be (exact = false).
std::optional<TableSizes> table_sizes(const Config& config);
/// The table lengths of a generated header (exact).
TableSizes table_sizes(const Generated& generated);

/// Throws ConfigError (key 'period', or 'sensors' when the point-sensor table
/// dominates) naming the sizes, the keys they follow from and the budget, when
/// the tables would exceed config.max_table_bytes; for outlet feedback, when
/// the bulk of the filters would.
void check_table_budget(const Config& config);
/// Outlet feedback: throws ConfigError (key 'filter_tolerance' when the file sets
/// it, else 'period') when the filters generate() cut exceed max_table_bytes.
void check_table_budget(const Generated& generated);

}  // namespace pide::gains
