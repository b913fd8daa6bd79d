// pide/gains/scratch_files.hpp - names of scratch files, and the removal of those a
// killed process left behind.
//
//     <prefix><pid>-<n>     e.g. gains.hpp.tmp-4711-0, .host_sim-new-4711-0
//
// A scratch name carries the process that made it. One is abandoned when that process
// no longer runs, or when it is this process and not registered here
// (interrupt_cleanup.hpp): a process with the same id, after a restart of a container.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace pide::gains {

/// "<pid>-<n>", n counting the calls of this process.
std::string scratch_tag();

/// Whether name is prefix + "<pid>-<n>" of an abandoned scratch file (see above), in dir.
bool is_abandoned_scratch(const std::filesystem::path& dir, const std::string& name, std::string_view prefix);

/// Removes (with their contents) the entries of dir named by one of the prefixes that
/// are abandoned; returns their names. A missing dir has none.
std::vector<std::string> remove_abandoned_scratch(const std::filesystem::path& dir,
                                                  const std::vector<std::string>& prefixes);

}  // namespace pide::gains
