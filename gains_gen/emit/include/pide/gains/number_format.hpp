// pide/gains/number_format.hpp - numbers printed so that they read back exactly.
//
// shortest_decimal(v): the shortest decimal string that parses back to the same
// double (std::to_chars without precision), e.g. 0.1 -> "0.1", 1e-300 -> "1e-300".
// C++ literals add what the language needs to keep the type:
//
//     double_literal(1.0)  -> "1.0"        float_literal(0.1f) -> "0.1f"
//     double_literal(2e-5) -> "2e-05"      float_literal(3.0f) -> "3.0f"
//
// The compiler rounds a decimal literal to the nearest value of its type, so
// the shortest round-trip string of a float (or double) gives back the same
// bits. Non-finite values have no literal and are rejected (std::domain_error).
//
// three_significant(v) is for messages and comments, not for data: printf's
// "%.3g", e.g. 1.23456e-5 -> "1.23e-05", inf -> "inf".
#pragma once

#include <string>

namespace pide::gains {

std::string shortest_decimal(double value);
std::string shortest_decimal(float value);
std::string double_literal(double value);
std::string float_literal(float value);
std::string three_significant(double value);

}  // namespace pide::gains
