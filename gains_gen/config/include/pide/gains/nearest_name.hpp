// pide/gains/nearest_name.hpp - "did you mean ...?" for a mistyped key or option.
//
// The distance is the optimal string alignment distance (Levenshtein with
// transpositions of neighbours: "peroid" -> "period" is 1), ignoring case. A
// known name is suggested when it is the nearest one and at most
// max(1, length / 3) edits away (so "x" does not suggest "c"), the first of
// equally near names in the given order.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace pide::gains {

/// Edits (insert, delete, substitute, swap neighbours) from a to b, case ignored.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The known name nearest to name within the limit above, if any.
std::optional<std::string_view> nearest_name(std::string_view name, std::span<const std::string_view> known);

/// " (did you mean 'NAME'?)" for nearest_name, or "" when there is none.
std::string did_you_mean(std::string_view name, std::span<const std::string_view> known);

}  // namespace pide::gains
