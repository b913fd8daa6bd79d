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
#pragma once

#include <cstddef>
#include <optional>

#include "pide/gains/config.hpp"
#include "pide/gains_format.hpp"

namespace pide::gains {

inline constexpr double kCountableEntries = 1e15;

struct TableSizes {
    pide::TableLengths lengths;     ///< entries of each table
    std::size_t scalar_bytes = 0;  ///< sizeof(float) or sizeof(double)

    std::size_t entries() const { return lengths.total(); }
    std::size_t bytes() const { return entries() * scalar_bytes; }
};

/// The table lengths of config's header; nullopt above kCountableEntries.
std::optional<TableSizes> table_sizes(const Config& config);

/// Throws ConfigError (key 'period', or 'sensors' when the point-sensor table
/// dominates) naming the sizes, the keys they follow from and the budget, when
/// the tables would exceed config.max_table_bytes.
void check_table_budget(const Config& config);

}  // namespace pide::gains
