// pide/gains/digest.hpp - the configuration digest written into the header.
//
// The digest is FNV-1a 64 (pide/gains/fnv1a.hpp) of the canonical form.
//
// The canonical form of a configuration is one "key=value" line per key, in a
// fixed key order, with every default filled in, numbers as shortest
// round-trip decimals, expressions without whitespace and tables replaced by
// the FNV-1a 64 digest of their bytes (so moving a table file does not change
// the digest, editing it does). Comments, blank lines, spacing and key order
// of the file do not change it, nor does max_table_bytes (a check of
// gains_gen that does not change the header). Outlet feedback has no sensors,
// reconstruction and source_correction lines and ends with feedback=outlet and
// filter_tolerance=...; a state-feedback configuration has no such lines (its
// digest is that of the format before outlet feedback). history_sums and
// history_tolerance have lines only when they differ from the defaults.
#pragma once

#include <cstdint>
#include <string>

#include "pide/gains/config.hpp"
#include "pide/gains/fnv1a.hpp"

namespace pide::gains {

std::string canonical_form(const Config& config);
std::uint64_t config_digest(const Config& config);
std::string hex_digest(std::uint64_t digest);  ///< "0x" and 16 lower-case hex digits

}  // namespace pide::gains
