// Command line of gains_gen (run by pide/gains_cli/app.hpp). The options are
// one table (options.cpp) that the parser, the unknown-option message and
// usage_text(), the --help, are made from; docs/reference.md repeats its
// synopses (tests/cmake_integration/check_usage.cmake compares them).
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
