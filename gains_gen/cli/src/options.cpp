// gains_gen's options as one table: the parser reads an argument by its row,
// the unknown-option message suggests the rows' names, and --help lists them.
#include "options.hpp"

#include <algorithm>
#include <array>

#include "pide/gains/nearest_name.hpp"

namespace pide::gains_cli {

namespace {

/// The options as given, before the checks of their combination.
struct Given {
    std::optional<std::string> config, header, csv, report, c_header, c_source, c_prefix;
    bool help = false, version = false, repair = false;
};

struct OptionRow {
    std::string_view name;
    std::string_view alias;                             ///< another spelling ("-h"), not suggested
    std::string_view value;                             ///< the value's name in the help ("FILE"); empty for a switch
    std::optional<std::string> Given::*text = nullptr;  ///< where the value goes (an option with a value)
    bool Given::*flag = nullptr;                        ///< what the switch sets (a switch)
    bool once = true;                                   ///< an error when given twice
    std::string_view help;  ///< its lines in --help ('\n' between them); empty: only in the synopses
};

constexpr std::array kOptions{
    OptionRow{"--config", "", "FILE", &Given::config, nullptr, true, "plant configuration (key = value lines)"},
    OptionRow{"--out", "", "HEADER", &Given::header, nullptr, true, "the constexpr gains header to write"},
    OptionRow{"--csv", "", "DIR", &Given::csv, nullptr, true,
              "also write J1.csv, G1.csv, J0.csv, K.csv, J.csv into DIR\n"
              "(feedback = outlet: K.csv, J.csv, P1.csv, P.csv, KY.csv, KU.csv)"},
    OptionRow{"--report", "", "FILE", &Given::report, nullptr, true,
              "also write a JSON report (grid, error estimate, solve time)"},
    OptionRow{"--c-header", "", "FILE", &Given::c_header, nullptr, true,
              "also write the C interface (CMSIS style, both feedback kinds): the C header"},
    OptionRow{"--c-source", "", "FILE", &Given::c_source, nullptr, true,
              "and its C++ source (includes HEADER and the controller's header)"},
    OptionRow{"--c-prefix", "", "NAME", &Given::c_prefix, nullptr, true,
              "prefix of its type, functions (NAME_instance, NAME_step) and macros\n"
              "(NAME_SENSOR_COUNT, upper case);\n"
              "default: the configuration's namespace with '::' as '_'"},
    OptionRow{"--repair", "", "", nullptr, &Given::repair, true,
              "only finish the commit of a killed run (HEADER.journal) and remove\n"
              "the scratch files of these outputs (every run does this first)"},
    OptionRow{"--version", "", "", nullptr, &Given::version, false, "print gains_gen's version"},
    OptionRow{"--help", "-h", "", nullptr, &Given::help, false, ""},
};

constexpr std::string_view kSynopses =
    "usage: gains_gen --config FILE --out HEADER [--csv DIR] [--report FILE.json]\n"
    "                 [--c-header FILE.h --c-source FILE.cpp [--c-prefix NAME]]\n"
    "       gains_gen --repair --out HEADER [--csv DIR] [--report FILE.json] [--c-header FILE.h --c-source "
    "FILE.cpp]\n"
    "       gains_gen --help | --version\n";
constexpr std::string_view kExitCodes = "exit codes: 0 ok, 2 usage or configuration error, 3 numerical failure\n";
constexpr std::size_t kNameColumn = 17;  ///< width of "--c-header FILE  "

constexpr auto kOptionNames = [] {
    std::array<std::string_view, kOptions.size()> names{};
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = kOptions[i].name;
    return names;
}();

const OptionRow& row_of(const std::string& argument) {
    for (const OptionRow& row : kOptions)
        if (argument == row.name || (!row.alias.empty() && argument == row.alias)) return row;
    throw UsageError("unknown option '" + argument + "'" + pide::gains::did_you_mean(argument, kOptionNames));
}

/// "  --config FILE    plant configuration ...", continuation lines under the text.
std::string help_lines(const OptionRow& row) {
    std::string name(row.name);
    if (!row.value.empty()) name.append(" ").append(row.value);
    name.resize(std::max(kNameColumn, name.size() + 1), ' ');
    std::string lines;
    std::string_view text = row.help;
    for (bool first = true; !text.empty(); first = false) {
        const std::size_t end = text.find('\n');
        lines.append("  ").append(first ? name : std::string(kNameColumn, ' ')).append(text.substr(0, end));
        lines.push_back('\n');
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    }
    return lines;
}

/// Reads the argument at i (and its value, advancing i) into given.
void read_option(const std::vector<std::string>& arguments, std::size_t& i, Given& given) {
    const std::string& argument = arguments[i];
    const OptionRow& row = row_of(argument);
    if (row.flag) {
        if (row.once && given.*row.flag) throw UsageError("option '" + argument + "' given twice");
        given.*row.flag = true;
        return;
    }
    if (i + 1 == arguments.size() || arguments[i + 1].empty())
        throw UsageError("option '" + argument + "' needs a value");
    if ((given.*row.text).has_value()) throw UsageError("option '" + argument + "' given twice");
    given.*row.text = arguments[++i];
}

/// The options that need or exclude each other.
void check_combination(const Given& given) {
    if (!given.config && !given.repair) throw UsageError("missing --config FILE");
    if (!given.header) throw UsageError("missing --out HEADER");
    if (given.repair && (given.config || given.c_prefix))
        throw UsageError(std::string("--repair takes the outputs only, not ") +
                         (given.config ? "--config" : "--c-prefix"));
    if (given.c_header.has_value() != given.c_source.has_value())
        throw UsageError(given.c_header ? "--c-header needs --c-source FILE" : "--c-source needs --c-header FILE");
    if (given.c_prefix && !given.c_header) throw UsageError("--c-prefix needs --c-header FILE and --c-source FILE");
}

}  // namespace

const char* usage_text() {
    static const std::string text = [] {
        std::string usage(kSynopses);
        for (const OptionRow& row : kOptions) usage += help_lines(row);
        return usage + std::string(kExitCodes);
    }();
    return text.c_str();
}

Options parse_options(const std::vector<std::string>& arguments) {
    Given given;
    for (std::size_t i = 0; i < arguments.size(); ++i) read_option(arguments, i, given);
    Options options;
    options.help = given.help;
    options.version = given.version;
    options.repair = given.repair;
    if (options.help || options.version) return options;
    check_combination(given);
    options.config_path = given.config.value_or("");
    options.header_path = *given.header;
    options.csv_directory = given.csv;
    options.report_path = given.report;
    options.c_header_path = given.c_header;
    options.c_source_path = given.c_source;
    options.c_prefix = given.c_prefix;
    return options;
}

}  // namespace pide::gains_cli
