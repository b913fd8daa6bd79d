// pide/host_sim/option_values.hpp - the values of host_sim's options, checked.
//
// Each parser takes the option as given (for the message) and its text, and returns
// the value or throws a UsageError "option NAME: value 'TEXT': why", the text cut
// to kEchoLength characters. Numbers are whole (from_chars) and finite; an
// expression in s (--v0, --p0) is compiled as the same text in x, its errors
// reported in s.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "pide/gains/expression.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Longest value echoed in a message.
inline constexpr std::size_t kEchoLength = 80;

/// value as messages echo it: at most kEchoLength bytes, a longer one as its
/// beginning, "..." and its end (no UTF-8 sequence split).
std::string echoed(std::string_view value);

/// Throws the UsageError for option's value.
[[noreturn]] void fail_value(std::string_view option, std::string_view value, std::string_view why);

double parse_number(std::string_view option, std::string_view text);
/// A number in (low, high].
double parse_in_range(std::string_view option, std::string_view text, double low, double high);
std::uint64_t parse_unsigned(std::string_view option, std::string_view text);
/// An expression in x, or (in_s) in s.
pide::gains::Expression parse_expression(std::string_view option, std::string_view text, bool in_s);
/// One of pide::sim::kScenarios' words.
pide::sim::Scenario parse_scenario(std::string_view text);
/// --d2-true: in (0, kMaxTrueDelay] and at least one step of the finest plant grid.
double parse_true_d2(std::string_view option, std::string_view text);
/// --plant-grid: 2 .. kMaxPlantGrid.
std::size_t parse_plant_grid(std::string_view option, std::string_view text);
/// --noise: 0 .. kMaxNoiseSigma.
double parse_noise_sigma(std::string_view option, std::string_view text);
/// "a:b:n" -> n equally spaced values from a to b (n >= 1; n == 1 needs a == b).
std::vector<double> parse_range(std::string_view option, std::string_view text);
/// "p1,p2,..." -> the values, each > 0.
std::vector<double> parse_positive_list(std::string_view option, std::string_view text);

}  // namespace pide::host_sim
