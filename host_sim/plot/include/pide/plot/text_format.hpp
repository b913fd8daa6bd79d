// pide/plot/text_format.hpp - numbers and text as they appear inside SVG/HTML.
//
// compact_number(v, digits): shortest "%.{digits}g" form with the exponent
// shortened ("1e-05" -> "1e-5", "2.5e+06" -> "2.5e6"); values within
// 1e-300 of zero print as "0". coordinate(v): a pixel coordinate rounded to
// 0.1 px without trailing zeros ("12", "12.5", "-3.1"). escape_xml(s): the
// five XML special characters replaced by entities, so any label is safe in
// element text and in attribute values.
#pragma once

#include <string>
#include <string_view>

namespace pide::plot {

std::string compact_number(double value, int significant_digits = 4);
std::string coordinate(double pixel);
std::string escape_xml(std::string_view text);

}  // namespace pide::plot
