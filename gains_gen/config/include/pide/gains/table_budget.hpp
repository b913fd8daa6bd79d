// pide/gains/table_budget.hpp - the bytes of a header's gain tables, known from
// the configuration alone (no kernel solve), and the max_table_bytes budget.
//
//     entries = j1 + g1 + j0 + spatial_correction + outlet_correction
//       j1                 (M-1)R + 1                        pide::layout::spatial_node_count
//       g1, j0             delay_grid(D2, T), delay_grid(D1, T).node_count
//       spatial_correction L_s (M-1)   } pide::make_law_shape, only when the
//       outlet_correction  L_c         } source-term correction is active
//     bytes = entries * sizeof(Scalar)          Scalar = float (4) or double (8)
//
// These are the lengths header_text() emits (one definition: pide::layout and
// the firmware's law shape). A period far below the sensor spacing or the
// delays makes R and D/T huge; above kCountableEntries (a bound computed in
// double) the lengths are not counted, since the casts would overflow: such
// tables are far above the largest accepted budget (kLargestMaxTableBytes).
#pragma once

#include <cstddef>
#include <optional>

#include "pide/gains/config.hpp"

namespace pide::gains {

inline constexpr double kCountableEntries = 1e15;

struct TableSizes {
    std::size_t j1 = 0;                  ///< entries
    std::size_t g1 = 0;                  ///< entries
    std::size_t j0 = 0;                  ///< entries
    std::size_t spatial_correction = 0;  ///< entries, 0 without the source-term correction
    std::size_t outlet_correction = 0;   ///< entries, 0 without the source-term correction
    std::size_t scalar_bytes = 0;        ///< sizeof(float) or sizeof(double)

    std::size_t entries() const { return j1 + g1 + j0 + spatial_correction + outlet_correction; }
    std::size_t bytes() const { return entries() * scalar_bytes; }
};

/// The table lengths of config's header; nullopt above kCountableEntries.
std::optional<TableSizes> table_sizes(const Config& config);

/// Throws ConfigError (key 'period', or 'sensors' when the point-sensor table
/// dominates) naming the sizes, the keys they follow from and the budget, when
/// the tables would exceed config.max_table_bytes.
void check_table_budget(const Config& config);

}  // namespace pide::gains
