// Test helper: a small independent well-formedness check for generated SVG/HTML.
// Balanced, properly nested tags; self-closing tags; quotes balanced inside
// tags; every '&' in text or attributes starts a known entity.
// find_elements() reads elements back (attributes and text) for structural checks.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace pide::plot::test {

/// Empty string when well formed, otherwise a description of the first problem.
std::string xml_problem(std::string_view document);

/// Number of elements named `name` (opening or self-closing tags).
std::size_t count_elements(std::string_view document, std::string_view name);

struct XmlElement {
    std::map<std::string, std::string> attributes;  ///< as written (entities not decoded)
    std::string text;                               ///< inner text, child tags removed

    bool has(const std::string& key) const { return attributes.count(key) != 0; }
    std::string attribute(const std::string& key) const {
        const auto it = attributes.find(key);
        return it == attributes.end() ? std::string() : it->second;
    }
};

/// Every element named `name` in document order (nested elements of the same name included).
std::vector<XmlElement> find_elements(std::string_view document, std::string_view name);

/// The elements named `name` whose text is exactly `text`.
std::vector<XmlElement> elements_with_text(std::string_view document, std::string_view name, std::string_view text);

}  // namespace pide::plot::test
