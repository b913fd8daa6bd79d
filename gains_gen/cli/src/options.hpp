// Command line of gains_gen (run by pide/gains_cli/app.hpp):
//
//     gains_gen --config FILE --out HEADER [--csv DIR] [--report FILE.json]
//               [--c-header FILE.h --c-source FILE.cpp [--c-prefix NAME]]
//     gains_gen --repair --out HEADER [--csv DIR] [--report FILE.json] [--c-header FILE.h --c-source FILE.cpp]
//     gains_gen --help | --version
//
// Exit codes: 0 success, 2 usage, configuration or output error, 3 numerical failure.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pide/gains_cli/app.hpp"

namespace pide::gains_cli {

struct Options {
    std::string config_path;
    std::string header_path;
    std::optional<std::string> csv_directory;
    std::optional<std::string> report_path;
    std::optional<std::string> c_header_path;  ///< with c_source_path: the C interface
    std::optional<std::string> c_source_path;
    std::optional<std::string> c_prefix;  ///< default: pide::gains::default_c_prefix
    bool repair = false;                  ///< only finish an interrupted commit and remove scratch files
    bool help = false;
    bool version = false;
};

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

const char* usage_text();

/// Throws UsageError on unknown, repeated or incomplete options.
Options parse_options(const std::vector<std::string>& arguments);

}  // namespace pide::gains_cli
