// The key table (pide/gains/config_keys.hpp) against docs/reference.md, read
// from the source tree: the same keys, each documented by the row the table
// gives; and against the parser: every key read by its producer, every other
// name refused with the table's names.
#include "pide/gains/config_keys.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pide/gains/config.hpp"

namespace {

using pide::gains::config_key_names;
using pide::gains::config_keys;

constexpr std::string_view kKeyTableHeader = "| key | value | default |";

/// The lines of the configuration file's key table in docs/reference.md (header and rule excluded).
std::vector<std::string> documented_rows() {
    std::ifstream in(PIDE_REFERENCE_DOC);
    REQUIRE_MESSAGE(in, "cannot read " PIDE_REFERENCE_DOC);
    std::vector<std::string> rows;
    std::string line;
    bool section = false, table = false;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) section = line == "## The configuration file";
        if (section && line == kKeyTableHeader) {
            table = true;
            std::getline(in, line);  // | --- | --- | --- |
            continue;
        }
        if (!table) continue;
        if (line.rfind("| ", 0) != 0) break;
        rows.push_back(line);
    }
    return rows;
}

/// The key of a row "| `name` | value | default |", or "" when the row has another form.
std::string row_key(const std::string& row) {
    const std::size_t open = row.find('`'), close = row.find('`', open + 1);
    if (row.rfind("| `", 0) != 0 || close == std::string::npos || row.compare(close + 1, 3, " | ") != 0) return "";
    return row.substr(open + 1, close - open - 1);
}

/// The row the table documents a key with.
std::string expected_row(const pide::gains::ConfigKey& key) {
    return "| `" + std::string(key.name) + "` | " + std::string(key.doc.value) + " | " +
           std::string(key.doc.default_value) + " |";
}

const std::string kMinimal =
    "c = sin(pi * x)\n"
    "f = exp(x + y^2)\n"
    "D1 = 1\n"
    "D2 = 2\n"
    "period = 0.1\n"
    "sensors = 11\n";

/// kMinimal with `key = value` instead of its own line for key, or added; a table key
/// (c_table) replaces its expression key (c).
std::string with_key(std::string_view key, const std::string& value) {
    const std::string name(key);
    const std::string replaced = name.size() > 6 && name.ends_with("_table") ? name.substr(0, name.size() - 6) : name;
    std::istringstream lines(kMinimal);
    std::string text, line;
    while (std::getline(lines, line))
        if (line.rfind(replaced + " =", 0) != 0) text += line + "\n";
    return text + name + " = " + value + "\n";
}

std::string error_of(const std::string& text) {
    try {
        pide::gains::parse_config(text, "plant.conf");
    } catch (const pide::gains::ConfigError& error) {
        return error.what();
    }
    return "";
}

}  // namespace

TEST_CASE("config keys: the table's names are distinct and its docs set") {
    std::set<std::string_view> names;
    REQUIRE(config_key_names().size() == config_keys().size());
    for (std::size_t i = 0; i < config_keys().size(); ++i) {
        const auto& key = config_keys()[i];
        CAPTURE(key.name);
        CHECK(names.insert(key.name).second);
        CHECK(config_key_names()[i] == key.name);
        CHECK(static_cast<bool>(key.produce));
        CHECK(!key.doc.value.empty());
        CHECK(!key.doc.default_value.empty());
        CHECK(key.doc.value.find(" | ") == std::string_view::npos);  // one cell each
        CHECK(key.doc.default_value.find(" | ") == std::string_view::npos);
    }
}

TEST_CASE("config keys: docs/reference.md documents every key of the table, and only those, with its doc") {
    const std::vector<std::string> rows = documented_rows();
    REQUIRE_MESSAGE(!rows.empty(), "no table '" << kKeyTableHeader << "' in section '## The configuration file' of "
                                                << PIDE_REFERENCE_DOC);
    std::map<std::string, std::string> documented;
    for (const std::string& row : rows) {
        CAPTURE(row);
        const std::string key = row_key(row);
        REQUIRE_MESSAGE(!key.empty(), "a row of the key table is not of the form '| `key` | value | default |'");
        CHECK_MESSAGE(documented.emplace(key, row).second, "key '" << key << "' documented twice");
    }
    for (const auto& key : config_keys()) {
        const std::string name(key.name);
        const auto row = documented.find(name);
        if (row == documented.end()) {
            FAIL_CHECK("key '" << name << "' of the key table is not documented in " << PIDE_REFERENCE_DOC
                               << "; add the row\n"
                               << expected_row(key));
            continue;
        }
        CHECK_MESSAGE(row->second == expected_row(key),
                      "the doc of key '" << name << "' differs from the key table "
                                         << "(gains_gen/config/src/config_keys.cpp): its row is\n"
                                         << expected_row(key) << "\nbut " << PIDE_REFERENCE_DOC << " has\n"
                                         << row->second);
        documented.erase(row);
    }
    for (const auto& [name, row] : documented)
        FAIL_CHECK("key '" << name << "' is documented in " << PIDE_REFERENCE_DOC
                           << " but not in the key table (gains_gen/config/src/config_keys.cpp)");
}

TEST_CASE("config keys: the parser reads every key of the table through its producer") {
    for (const std::string_view key : config_key_names()) {
        CAPTURE(key);
        // Every producer refuses '@' (a table key: no such file); the keys above it in the table are valid.
        const std::string message = error_of(with_key(key, "@"));
        CHECK_MESSAGE(message.find("key '" + std::string(key) + "': value '@': ") != std::string::npos, message);
        CHECK(message.find("unknown key") == std::string::npos);
    }
}

TEST_CASE("config keys: a name outside the table is refused, naming the nearest key and listing the table's") {
    std::string list;
    for (const std::string_view key : config_key_names()) list += (list.empty() ? "" : ", ") + std::string(key);
    for (const std::string_view key : config_key_names()) {
        const std::string typo = std::string(key) + "x";  // one edit from key, two or more from the others
        CAPTURE(typo);
        const std::string message = error_of(kMinimal + typo + " = 1\n");
        CHECK(message == "plant.conf:7: key '" + typo + "': value '1': unknown key (did you mean '" + std::string(key) +
                             "'?) (known keys: " + list + ")");
    }
}
