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

#include <cstddef>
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

/// Largest configuration or table file that is read: 64 MiB (a table of a
/// million knots takes some 20 MB).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

enum class FileKind {
    regular,  ///< a regular file only (tables): a pipe or device is refused, without waiting on it
    any,      ///< also a pipe or device (the configuration: --config <(...))
};

/// Whole file as bytes, at most kMaxInputFileBytes; throws
/// TableError("cannot read 'FILE': reason") for a directory, a file that is
/// not of `kind`, or a larger one.
std::string read_text_file(const std::filesystem::path& path, FileKind kind = FileKind::regular);

CubicSpline parse_c_table(std::string_view contents, std::string_view source_name);
BicubicSpline parse_f_table(std::string_view contents, std::string_view source_name);

}  // namespace pide::gains
