// The C interface files of gains_gen's --c-header / --c-source (pide/gains/c_api_writer.hpp).
// The source includes the C header and the gains header (--out) by their
// paths relative to the source's folder, so it compiles wherever the three
// files are, as long as pide/controller.hpp is on the include path.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "options.hpp"
#include "pide/gains/generate.hpp"

namespace pide::gains_cli {

/// The prefix of the C interface: --c-prefix, or the namespace's.
std::string c_api_prefix(const Options& options, const pide::gains::Config& config);

/// Why the C interface cannot be written for this configuration (empty: it can): a prefix
/// that is not a usable C identifier prefix is refused, naming where it came from.
std::string c_api_problem(const Options& options, const pide::gains::Config& config);

/// The C header and the C++ source (path, text) for options.c_header_path and options.c_source_path.
std::vector<std::pair<std::filesystem::path, std::string>> c_api_outputs(const Options& options,
                                                                         const pide::gains::Generated& generated);

}  // namespace pide::gains_cli
