// pide/gains/atomic_file.hpp - output files appear whole or not at all.
//
//     PATH.tmp-<pid>-<n>  written, closed   then   rename -> PATH
//
// The temporary sits in PATH's directory, so the rename never crosses file
// systems; it is a registered scratch file (interrupt_cleanup.hpp) until renamed;
// on any failure it is removed and OutputError names PATH and the reason. Missing
// parent directories are created. A set of files that must change together goes
// through commit_journal.hpp instead, from scratch files made by write_scratch_file.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pide::gains {

class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

/// PATH.tmp-<pid>-<n>: a fresh scratch name beside path.
std::filesystem::path scratch_path_beside(const std::filesystem::path& path);

/// Writes contents into a new scratch file beside target (creating target's folders),
/// registered for the interrupt cleanup; returns its path. OutputError names target.
/// commit_with_journal syncs it before the journal relies on it.
std::filesystem::path write_scratch_file(const std::filesystem::path& target, std::string_view contents);

/// Why path cannot be a folder or have one in it because it, or a folder on the way to
/// it, is a symbolic link to something that does not exist ("'p' is a symbolic link to
/// 't', which does not exist"); empty when there is no such link.
std::string dangling_link_problem(const std::filesystem::path& path);

/// create_directories(dir), with dangling_link_problem's message when a link is in the way.
void create_output_directories(const std::filesystem::path& dir, const std::filesystem::path& named);

}  // namespace pide::gains
