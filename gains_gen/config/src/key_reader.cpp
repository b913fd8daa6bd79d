#include "key_reader.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "pide/gains/config_keys.hpp"
#include "pide/gains/nearest_name.hpp"

namespace pide::gains {

namespace {

using text::quoted;
using text::trim;

/// "unknown key (did you mean ...?) (known keys: ...)", or why a key with a
/// byte order mark inside is unknown.
std::string unknown_key_problem(std::string_view key) {
    std::string list;
    for (const std::string_view known : config_key_names()) list += (list.empty() ? "" : ", ") + std::string(known);
    const bool bom = key.find("\xEF\xBB\xBF") != std::string_view::npos;
    return std::string(bom ? "unknown key: it contains a UTF-8 byte order mark (EF BB BF), "
                             "which is skipped only at the start of the file"
                           : "unknown key" + did_you_mean(key, config_key_names())) +
           " (known keys: " + list + ")";
}

bool known_key(std::string_view key) {
    for (const std::string_view known : config_key_names())
        if (known == key) return true;
    return false;
}

}  // namespace

std::optional<RawLine> next_line(text::Lines& lines, std::size_t& line) {
    std::string_view content;
    while (lines.next(content, line)) {
        content = trim(content.substr(0, content.find('#')));
        if (content.empty()) continue;
        const std::size_t equals = content.find('=');
        if (equals == std::string_view::npos) return RawLine{std::nullopt, content};
        return RawLine{trim(content.substr(0, equals)), trim(content.substr(equals + 1))};
    }
    return std::nullopt;
}

std::filesystem::path resolve_table(std::string_view source, const std::string& path) {
    const std::filesystem::path table(path);
    if (table.is_absolute()) return table;
    return std::filesystem::path(source).parent_path() / table;
}

ConfigEntries::ConfigEntries(std::string_view text, std::string_view source_name) : source_(source_name) {
    text::Lines lines(text);
    std::size_t line = 0;
    while (auto raw = next_line(lines, line)) {
        if (!raw->key)
            throw ConfigError(source_ + ":" + std::to_string(line) + ": expected 'key = value', found " +
                              quoted(raw->value));
        add(ConfigEntry{line, std::string(*raw->key), std::string(raw->value)});
    }
}

void ConfigEntries::add(ConfigEntry entry) {
    if (!known_key(entry.key)) fail(entry, unknown_key_problem(entry.key));
    if (const auto previous = entries_.find(entry.key); previous != entries_.end())
        fail(entry, "duplicate key (first set on line " + std::to_string(previous->second.line) + ")");
    std::string key = entry.key;
    entries_.emplace(std::move(key), std::move(entry));
}

const ConfigEntry& ConfigEntries::at(std::string_view key) const {
    const auto found = entries_.find(key);
    if (found == entries_.end())
        throw ConfigError(source_ + ": key '" + std::string(key) + "': missing (this key is required)");
    return found->second;
}

void ConfigEntries::fail(const ConfigEntry& entry, const std::string& what) const {
    throw ConfigError(text::key_message(source_, entry.line, entry.key, entry.value, what));
}

namespace {

/// from_chars of text after an optional leading '+': the value, whether the whole text was read, and the error.
struct NumberScan {
    double value = 0.0;
    bool whole = false;
    std::errc error = std::errc();
};

NumberScan scan_number(std::string_view text) {
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    NumberScan scan;
    const auto [last, error] = std::from_chars(text.data(), text.data() + text.size(), scan.value);
    scan.whole = !text.empty() && last == text.data() + text.size();
    scan.error = error;
    return scan;
}

}  // namespace

std::optional<double> parse_number(std::string_view text) {
    const NumberScan scan = scan_number(text);
    if (!scan.whole || scan.error != std::errc() || !std::isfinite(scan.value)) return std::nullopt;
    return scan.value;
}

std::string number_problem(std::string_view text) {
    if (const NumberScan scan = scan_number(text); scan.whole && scan.error == std::errc::result_out_of_range)
        return text::range_problem(text.front() == '+' ? text.substr(1) : text);
    return "malformed number";
}

double KeyReader::number() const {
    const auto value = parse_number(entry().value);
    if (!value) fail(number_problem(entry().value));
    return *value;
}

double KeyReader::positive_number() const {
    const double value = number();
    if (!(value > 0.0)) fail("must be > 0");
    return value;
}

std::size_t KeyReader::integer_at_least(std::size_t minimum) const {
    return integer_in(minimum, std::numeric_limits<std::size_t>::max(), "");
}

std::size_t KeyReader::integer_in(std::size_t minimum, std::size_t maximum, std::string_view why) const {
    const std::string& text = entry().value;
    std::size_t value = 0;
    const auto [last, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    const bool whole = !text.empty() && last == text.data() + text.size();
    if (whole && error == std::errc::result_out_of_range)
        fail(maximum == std::numeric_limits<std::size_t>::max()
                 ? "out of range (larger than " + std::to_string(maximum) + ")"
                 : "out of range: must be <= " + std::to_string(maximum) + std::string(why));
    if (!whole || error != std::errc()) fail("malformed integer (a whole number is expected)");
    if (value < minimum) fail("must be >= " + std::to_string(minimum));
    if (value > maximum) fail("must be <= " + std::to_string(maximum) + std::string(why));
    return value;
}

std::pair<double, double> KeyReader::ordered_pair() const {
    const std::string_view value = entry().value;
    const std::size_t comma = value.find(',');
    if (comma == std::string_view::npos) fail("expected two numbers 'lo, hi'");
    const std::string_view lo_text = trim(value.substr(0, comma));
    const std::string_view hi_text = trim(value.substr(comma + 1));
    const auto lo = parse_number(lo_text);
    const auto hi = parse_number(hi_text);
    if (!lo || !hi) fail(number_problem(!lo ? lo_text : hi_text) + " (expected two finite numbers 'lo, hi')");
    if (!(*lo < *hi)) fail("needs lo < hi");
    return {*lo, *hi};
}

}  // namespace pide::gains
