// The entries of one configuration text (ConfigEntries), and one key of it as
// its producer reads it (KeyReader): typed values, and errors in the form
// "FILE:LINE: key 'k': value 'v': what" (a missing key: "FILE: key 'k': ...").
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "pide/gains/config.hpp"
#include "text.hpp"

namespace pide::gains {

struct ConfigEntry {
    std::size_t line = 0;
    std::string key;
    std::string value;
};

/// One non-blank line of a configuration: key and value, or (no key) the
/// content of a line without '='.
struct RawLine {
    std::optional<std::string_view> key;
    std::string_view value;
};

/// The next non-blank, non-comment line (text::Lines skips a byte order mark
/// at the start); line is its number.
std::optional<RawLine> next_line(text::Lines& lines, std::size_t& line);

/// A table path of a configuration at source: absolute, or relative to its directory.
std::filesystem::path resolve_table(std::string_view source, const std::string& path);

/// The `key = value` lines of a configuration text, each key one of
/// config_keys() and set once; the constructor throws ConfigError otherwise.
class ConfigEntries {
public:
    ConfigEntries(std::string_view text, std::string_view source_name);

    const std::string& source() const { return source_; }
    bool has(std::string_view key) const { return entries_.find(key) != entries_.end(); }
    /// The entry of key; throws "FILE: key 'k': missing (this key is required)" when it is not set.
    const ConfigEntry& at(std::string_view key) const;
    const std::map<std::string, ConfigEntry, std::less<>>& all() const { return entries_; }

    [[noreturn]] void fail(const ConfigEntry& entry, const std::string& what) const;

private:
    void add(ConfigEntry entry);

    std::string source_;
    std::map<std::string, ConfigEntry, std::less<>> entries_;
};

/// A number as the configuration writes it: finite, an optional leading '+'.
std::optional<double> parse_number(std::string_view text);
/// Why parse_number rejected text: out of range (1e-400, 1e400), or malformed.
std::string number_problem(std::string_view text);

/// One key of the table, as its producer reads it from the file's entries.
class KeyReader {
public:
    KeyReader(const ConfigEntries& file, std::string_view name) : file_(file), name_(name) {}

    std::string_view name() const { return name_; }
    const ConfigEntries& file() const { return file_; }
    bool set() const { return file_.has(name_); }
    /// The key's entry; throws "missing (this key is required)" when it is not set.
    const ConfigEntry& entry() const { return file_.at(name_); }
    [[noreturn]] void fail(const std::string& what) const { file_.fail(entry(), what); }

    double number() const;
    double positive_number() const;
    /// A whole number in minimum .. maximum; `why` explains the maximum.
    std::size_t integer_in(std::size_t minimum, std::size_t maximum, std::string_view why) const;
    std::size_t integer_at_least(std::size_t minimum) const;
    /// 'lo, hi': two finite numbers, lo < hi.
    std::pair<double, double> ordered_pair() const;

    /// One of the named options, or fallback when the key is not set.
    template <typename Choice, std::size_t N>
    Choice choice(const std::array<std::pair<std::string_view, Choice>, N>& options, Choice fallback) const {
        if (!set()) return fallback;
        std::string list;
        for (const auto& [option, value] : options) {
            if (entry().value == option) return value;
            list += (list.empty() ? "" : ", ") + std::string(option);
        }
        fail("must be one of: " + list);
    }

private:
    const ConfigEntries& file_;
    std::string_view name_;
};

}  // namespace pide::gains
