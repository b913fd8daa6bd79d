// pide/gains/history_sums.hpp - the exponential-sum tables of a generation
// (history_sums = auto or exponential): the outlet and input coefficient arrays the
// controller uses, fitted (pide/gains/exponential_fit.hpp) and encoded for
// pide/exponential_history.hpp. With auto, a segment that takes no fewer
// instructions than its dot product is summed directly (pide/gains/history_cost.hpp),
// and with no segment kept in either ring the header has direct sums.
//
//     state feedback:  outlet = build_outlet_coefficients(shape, g1, j1, correction)
//                      input  = build_input_coefficients(shape, j0)          (pide/law_tables.hpp)
//     outlet feedback: outlet = k_y,  input = k_u[1..]
//
// in double, before any rounding to the header's scalar: the coefficients
// the controller sums, without the rounding noise of the stored tables (a
// float's rounding noise is not smooth, and would cut the segments short; the
// direct FIR of the rounded tables differs from these by that rounding as
// well). The kernel samples g1, j1, j0 are the generator's double tables and
// the correction is taken before its rounding, except under the law at the
// middle of the hold: its correction replaces the plain outlet weights as the
// header stores them (pide/gains/hold_midpoint.hpp), so there g1 and j1 are
// taken as stored, the plain part cancels exactly and the smooth midpoint
// weights are left (from the double tables, their rounding would stay in the
// array as noise of 1e-8 of max |c|, and the fit would need 30 segments
// instead of 2 for paper case (i) at T = 1 ms).
#pragma once

#include <vector>

#include "pide/gains/exponential_fit.hpp"

namespace pide::gains {

struct Generated;

struct HistorySumsDesign {
    std::vector<double> outlet;  ///< encoded words of the outlet ring (empty: direct)
    std::vector<double> input;   ///< encoded words of the input ring
    ExponentialFit outlet_fit, input_fit;
    bool fitted = false;   ///< the fits ran (history_sums = auto or exponential)
    double seconds = 0.0;  ///< wall time of both fits
};

/// The coefficient arrays the controller sums over its outlet and input rings.
struct HistoryCoefficients {
    std::vector<double> outlet;  ///< entry l: lag l
    std::vector<double> input;   ///< entry l: lag l + 1
};
HistoryCoefficients history_coefficients(const Generated& generated);

/// The encoded form of a fit (values already rounded to the scalar).
std::vector<double> encode_history_sums(const ExponentialFit& fit);

/// Fits and encodes both rings of a generation whose configuration has history_sums = auto or
/// exponential (auto: only the segments cheaper than their dot product; none: no words).
HistorySumsDesign design_history_sums(const Generated& generated);

}  // namespace pide::gains
