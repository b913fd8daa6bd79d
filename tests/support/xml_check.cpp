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

namespace {

bool is_tag_start(std::string_view doc, std::size_t pos, std::string_view name) {
    if (doc.substr(pos, name.size() + 1) != "<" + std::string(name)) return false;
    const std::size_t after = pos + name.size() + 1;
    return after < doc.size() && (doc[after] == ' ' || doc[after] == '>' || doc[after] == '/' || doc[after] == '\n');
}

std::string strip_tags(std::string_view inner) {
    std::string text;
    bool in_tag = false;
    for (const char ch : inner) {
        if (ch == '<')
            in_tag = true;
        else if (ch == '>')
            in_tag = false;
        else if (!in_tag)
            text += ch;
    }
    return text;
}

}  // namespace

std::vector<XmlElement> find_elements(std::string_view doc, std::string_view name) {
    std::vector<XmlElement> out;
    const std::string open = "<" + std::string(name);
    const std::string close = "</" + std::string(name) + ">";
    for (auto pos = doc.find(open); pos != std::string_view::npos; pos = doc.find(open, pos + 1)) {
        if (!is_tag_start(doc, pos, name)) continue;
        const auto end = doc.find('>', pos);
        if (end == std::string_view::npos) break;
        XmlElement element;
        std::string_view tag = doc.substr(pos + open.size(), end - pos - open.size());
        const bool self_closing = !tag.empty() && tag.back() == '/';
        std::size_t i = 0;
        while (i < tag.size()) {
            while (i < tag.size() && (tag[i] == ' ' || tag[i] == '\n' || tag[i] == '/')) ++i;
            const auto eq = tag.find('=', i);
            if (eq == std::string_view::npos) break;
            const auto quote = tag.find('"', eq);
            const auto quote_end = quote == std::string_view::npos ? quote : tag.find('"', quote + 1);
            if (quote_end == std::string_view::npos) break;
            element.attributes[std::string(tag.substr(i, eq - i))] =
                std::string(tag.substr(quote + 1, quote_end - quote - 1));
            i = quote_end + 1;
        }
        if (!self_closing) {
            std::size_t depth = 1;
            std::size_t scan = end + 1;
            std::size_t inner_end = doc.size();
            while (scan < doc.size()) {
                const auto next_open = doc.find(open, scan);
                const auto next_close = doc.find(close, scan);
                if (next_close == std::string_view::npos) break;
                if (next_open != std::string_view::npos && next_open < next_close &&
                    is_tag_start(doc, next_open, name)) {
                    const auto open_end = doc.find('>', next_open);
                    if (open_end != std::string_view::npos && doc[open_end - 1] != '/') ++depth;
                    scan = next_open + 1;
                    continue;
                }
                if (--depth == 0) {
                    inner_end = next_close;
                    break;
                }
                scan = next_close + 1;
            }
            element.text = strip_tags(doc.substr(end + 1, inner_end - end - 1));
        }
        out.push_back(std::move(element));
    }
    return out;
}

std::vector<XmlElement> elements_with_text(std::string_view doc, std::string_view name, std::string_view text) {
    std::vector<XmlElement> out;
    for (XmlElement& e : find_elements(doc, name)) {
        if (e.text == text) out.push_back(std::move(e));
    }
    return out;
}

}  // namespace pide::plot::test
