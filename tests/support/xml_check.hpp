// Test helper: a small independent well-formedness check for generated SVG/HTML.
// Balanced, properly nested tags; self-closing tags; quotes balanced inside
// tags; every '&' in text or attributes starts a known entity.
#pragma once

#include <string>
#include <string_view>

namespace pide::plot::test {

/// Empty string when well formed, otherwise a description of the first problem.
std::string xml_problem(std::string_view document);

/// Number of elements named `name` (opening or self-closing tags).
std::size_t count_elements(std::string_view document, std::string_view name);

}  // namespace pide::plot::test
