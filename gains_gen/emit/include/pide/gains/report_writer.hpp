// pide/gains/report_writer.hpp - the JSON report of one generation:
//
//     {"config": "...", "config_digest": "0x...", "grid": N,
//      "relative_error_estimate": e (Richardson, relative to max |table|),
//      "observed_order": p (of the last three solver grids; 0 without a third),
//      "max_abs_kernel": m, "solve_seconds": t, "rank": r, "reached_tolerance": true,
//      "reconstruction_factor": R, "table_bytes": b (all five tables at the header's scalar),
//      "max_table_bytes": budget,
//      "table_sizes": {"j1": n1, "g1": n2, "j0": n3, "spatial_correction": n4, "outlet_correction": n5}
//                     (entries of the five tables; b = (n1 + .. + n5) sizeof(scalar)),
//      "taps_per_step": L (multiply-adds of the controller's law per step, pide::LawShape::tap_count)}
#pragma once

#include <string>

#include "pide/gains/generate.hpp"

namespace pide::gains {

std::string report_json(const Generated& generated);

/// s as a JSON string literal (quotes, escapes of '"', '\\' and control
/// characters), always valid UTF-8: well-formed UTF-8 is copied, and each byte
/// that is not (a path need not be UTF-8) becomes \u00XX, XX its value. As
/// no character of s is written that way, the bytes can be told back.
std::string json_string(const std::string& s);

}  // namespace pide::gains
