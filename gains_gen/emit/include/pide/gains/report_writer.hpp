// pide/gains/report_writer.hpp - the JSON report of one generation:
//
//     {"config": "...", "config_digest": "0x...", "grid": N,
//      "relative_error_estimate": e (Richardson, relative to max |table|),
//      "observed_order": p (of the last three solver grids; 0 without a third),
//      "max_abs_kernel": m, "solve_seconds": t, "rank": r, "reached_tolerance": true,
//      "reconstruction_factor": R, "table_bytes": b (all the tables at the header's scalar),
//      "max_table_bytes": budget,
//      "table_sizes": {"j1": n1, "g1": n2, "j0": n3, "spatial_correction": n4, "outlet_correction": n5,
//                      "k_y": n6, "k_u": n7}
//                     (entries of each table of pide::kGainsTables; b = (n1 + .. + n7) sizeof(scalar);
//                     the tables of the other feedback kind are 0),
//      "feedback": "state" | "outlet",
//      "saturation": [lo, hi] | null, "sensor_range": [lo, hi] | null, "command_limit": B | null
//                     (the output stage and the fault checks the header configures),
//      and for outlet feedback:
//      "observer_grid": N (1/T), "gain_grid": M (the grid of P), "observer_rank": r (0 = dense f),
//      "filter_tolerance": tol, "filter_seconds": t (gain and filters),
//      "outlet_filter": {"taps": L_y, "window_s": (L_y - 1) T, "bulk_taps": B_y, "dropped_tail": d, "peak": max |k_y|},
//      "input_filter":  {"taps": L_u, "window_s": (L_u - 1) T, "bulk_taps": B_u, "dropped_tail": d, "peak": max |k_u|},
//      "history_sums": "exponential" | "direct" (the header's), "history_sums_setting": "auto" |
//      "exponential" | "direct" (the configuration's), and when the fits ran (auto, exponential)
//      "history_tolerance": tol, "history_seconds": t, "outlet_history" and "input_history":
//          {"poles": P, "direct_taps": D, "max_error": e (relative to the ring's max |coefficient|),
//           "segments": [{"first_lag", "taps", "block", "poles", "max_error", "cancellation", "block_growth"}],
//           "fallbacks": [{"first_lag", "taps", "reason"}] (runs left direct, and why: no fit, or
//           with auto the dot product's fewer instructions, pide/gains/history_cost.hpp)},
//      "taps_per_step": L (multiply-adds of the controller's law per step, pide::LawShape::tap_count)}
//
// generation_summary() is the summary line of the gains_gen command, e.g.
//     grid 40, relative error estimate 1e-06, 43 table entries, 41 taps per step, 172 of 262144 table bytes
// and for outlet feedback "..., outlet filters k_y 301 + k_u 501 taps (3 s + 5 s), 802 table entries, ...",
// followed, when the fits ran, by ", exponential history sums: P poles in S segments, D direct
// taps" (and the runs left direct) or ", history sums as dot products (no segment kept, see the
// report)".
#pragma once

#include <string>

#include "pide/gains/generate.hpp"

namespace pide::gains {

std::string report_json(const Generated& generated);

std::string generation_summary(const Generated& generated);

/// s as a JSON string literal (quotes, escapes of '"', '\\' and control
/// characters), always valid UTF-8: well-formed UTF-8 is copied, and each byte
/// that is not (a path need not be UTF-8) becomes \u00XX, XX its value. As
/// no character of s is written that way, the bytes can be told back.
std::string json_string(const std::string& s);

}  // namespace pide::gains
