// Command line of gains_gen (pide/gains_cli/app.hpp).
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
    bool help = false;
};

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

const char* usage_text();

/// Throws UsageError on unknown, repeated or incomplete options.
Options parse_options(const std::vector<std::string>& arguments);

}  // namespace pide::gains_cli
