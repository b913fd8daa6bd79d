// Durable writes for the output stage (POSIX): a file's bytes and a folder's entries
// reach the disk before the step that relies on them.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace pide::gains::detail {

/// Creates path (which must not exist) and writes contents, synced when sync; the reason
/// on failure, empty on success.
std::string write_new_file(const std::filesystem::path& path, std::string_view contents, bool sync);

/// Syncs a file's bytes to the disk (the scratch files, once, before the journal that
/// relies on them: one after another they cost less than each as it is written).
void sync_file(const std::filesystem::path& path);

/// Syncs a folder's entries (after a rename or removal in it); best effort.
void sync_directory(const std::filesystem::path& dir);

}  // namespace pide::gains::detail
