// pide/gains/table_file.hpp - plant coefficients given as tables instead of formulas.
//
// Comma-separated text; blank lines and lines starting with '#' are ignored.
//
//   c table (c_table = FILE): one row "x, c(x)" per knot, optionally preceded
//   by a header row (a first field that is not a number, e.g. "x,c"). Knots
//   strictly increasing, covering [0, 1], at least 4 of them.
//
//   f table (f_table = FILE): a matrix. The first row holds the y knots after
//   a corner cell that is ignored; every further row is an x knot followed by
//   f(x, y_j) for each y knot:
//
//       x\y, 0.0, 0.5, 1.0, ...
//       0.0, f00, f01, f02, ...
//       0.5, f10, f11, f12, ...
//
//   Both knot lists strictly increasing, covering [0, 1], at least 4 each.
//
// The tables are interpolated by not-a-knot cubic splines (pide/gains/spline.hpp).
// Errors name the table file and its line: "FILE:LINE: what is wrong".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "pide/gains/spline.hpp"

namespace pide::gains {

class TableError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Whole file as bytes; throws TableError("cannot read 'FILE': reason").
std::string read_text_file(const std::filesystem::path& path);

CubicSpline parse_c_table(std::string_view contents, std::string_view source_name);
BicubicSpline parse_f_table(std::string_view contents, std::string_view source_name);

}  // namespace pide::gains
