// pide/gains/csv_writer.hpp - the tables and kernel surfaces as CSV text.
//
//     J1.csv  y,value     one row per spatial node, value = J(1, y_i)
//     G1.csv  lag,value   one row per outlet lag, value = G(1, 1 - lag/D2)
//     J0.csv  lag,value   one row per input lag, value = J(lag/D1, 0)
//     K.csv   x,y,value   K(x, y) on 0 <= x <= y <= 1, step 1/kSurfaceIntervals
//     J.csv   s,y,value   J(s, y) on [0, 1]^2, same step
//
// Outlet feedback (no J1, G1, J0: the header has no kernel tables) adds:
//
//     P1.csv  x,p         p(x) = -P(x, 1), the observer's injection, at the gain's nodes x_i = i/M
//     P.csv   x,y,value   P(x, y) on 0 <= x <= y <= 1, step 1/kSurfaceIntervals
//                         (pide::solver::ObserverGain::kernel, linear on the grid's triangles)
//     KY.csv  lag,value   k_y[l] at lag l T [s]
//     KU.csv  lag,value   k_u[l] at lag l T [s] (k_u[0] the implicit term)
//
// Values are shortest round-trip decimals of the solver's doubles.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "pide/gains/generate.hpp"

namespace pide::gains {

inline constexpr std::size_t kSurfaceIntervals = 40;

/// (file name, contents) for each CSV file of the generation's feedback kind, in the order listed above.
std::vector<std::pair<std::string, std::string>> csv_files(const Generated& generated);

/// Every file name csv_files() can write, of both feedback kinds (outputs a caller reserves).
std::vector<std::string> csv_file_names();

}  // namespace pide::gains
