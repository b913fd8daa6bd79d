#include "xml_check.hpp"

#include <vector>

namespace pide::plot::test {

namespace {

bool entity_ok(std::string_view rest) {
    for (const std::string_view e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"}) {
        if (rest.substr(0, e.size()) == e) return true;
    }
    return false;
}

}  // namespace

std::string xml_problem(std::string_view doc) {
    std::vector<std::string> open;
    std::size_t i = 0;
    while (i < doc.size()) {
        if (doc[i] == '&') {
            if (!entity_ok(doc.substr(i))) return "bare & at " + std::to_string(i);
            ++i;
            continue;
        }
        if (doc[i] == '>') return "bare > at " + std::to_string(i);
        if (doc[i] != '<') {
            ++i;
            continue;
        }
        if (doc.substr(i, 2) == "<?") {
            const auto end = doc.find("?>", i);
            if (end == std::string_view::npos) return "unterminated <?";
            i = end + 2;
            continue;
        }
        if (doc.substr(i, 4) == "<!--") {
            const auto end = doc.find("-->", i);
            if (end == std::string_view::npos) return "unterminated comment";
            i = end + 3;
            continue;
        }
        if (doc.substr(i, 9) == "<!DOCTYPE" || doc.substr(i, 9) == "<!doctype") {
            i = doc.find('>', i) + 1;
            continue;
        }
        const auto end = doc.find('>', i);
        if (end == std::string_view::npos) return "unterminated tag at " + std::to_string(i);
        const std::string_view tag = doc.substr(i + 1, end - i - 1);
        if (tag.find('<') != std::string_view::npos) return "< inside tag at " + std::to_string(i);
        std::size_t quotes = 0;
        for (std::size_t k = 0; k < tag.size(); ++k) {
            if (tag[k] == '"') ++quotes;
            if (tag[k] == '&' && !entity_ok(tag.substr(k))) return "bare & in tag at " + std::to_string(i);
        }
        if (quotes % 2 != 0) return "unbalanced quotes in tag at " + std::to_string(i);
        if (!tag.empty() && tag[0] == '/') {
            const std::string name(tag.substr(1));
            if (open.empty()) return "closing </" + name + "> with nothing open";
            if (open.back() != name) return "closing </" + name + "> while <" + open.back() + "> is open";
            open.pop_back();
        } else {
            const auto name_end = tag.find_first_of(" \t\n/");
            const std::string name(tag.substr(0, name_end));
            if (name.empty()) return "empty tag name at " + std::to_string(i);
            const bool void_html = name == "meta" || name == "img" || name == "br" || name == "link";
            if (tag.back() != '/' && !void_html) open.push_back(name);
        }
        i = end + 1;
    }
    if (!open.empty()) return "<" + open.back() + "> never closed";
    return {};
}

std::size_t count_elements(std::string_view doc, std::string_view name) {
    std::size_t count = 0;
    // Built by appending: GCC 12 at -O3 reports a false -Wrestrict for "<" + std::string.
    std::string needle(1, '<');
    needle += name;
    for (auto pos = doc.find(needle); pos != std::string_view::npos; pos = doc.find(needle, pos + 1)) {
        const char next = pos + needle.size() < doc.size() ? doc[pos + needle.size()] : '\0';
        if (next == ' ' || next == '>' || next == '/') ++count;
    }
    return count;
}

}  // namespace pide::plot::test
