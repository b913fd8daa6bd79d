#include "pide/gains/atomic_file.hpp"

#include <system_error>

#include "file_sync.hpp"
#include "pide/gains/interrupt_cleanup.hpp"
#include "pide/gains/output_steps.hpp"
#include "pide/gains/scratch_files.hpp"

namespace pide::gains {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& reason) {
    throw OutputError("cannot write '" + path.string() + "': " + reason);
}

}  // namespace

std::string dangling_link_problem(const std::filesystem::path& path) {
    std::error_code error;
    for (std::filesystem::path at = path; !at.empty(); at = at.parent_path()) {
        if (std::filesystem::is_symlink(std::filesystem::symlink_status(at, error)) &&
            !std::filesystem::exists(std::filesystem::status(at, error))) {
            const std::filesystem::path target = std::filesystem::read_symlink(at, error);
            // Appended, not "literal" + std::string&&: GCC 12 -O3 reports a false -Wrestrict for that.
            std::string text(1, '\'');
            text.append(at.string()).append("' is a symbolic link to '").append(target.string());
            return text.append("', which does not exist (create it, or remove the link)");
        }
        if (at == at.parent_path()) break;
    }
    return {};
}

void create_output_directories(const std::filesystem::path& dir, const std::filesystem::path& named) {
    if (dir.empty()) return;
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (!error) return;
    const std::string dangling = dangling_link_problem(dir);
    fail(named, dangling.empty() ? error.message() : dangling);
}

std::filesystem::path scratch_path_beside(const std::filesystem::path& path) {
    std::filesystem::path scratch = path;
    scratch += ".tmp-" + scratch_tag();
    return scratch;
}

std::filesystem::path write_scratch_file(const std::filesystem::path& target, std::string_view contents) {
    create_output_directories(target.parent_path(), target);
    const std::filesystem::path scratch = scratch_path_beside(target);
    const ScratchGuard guard;
    register_scratch(scratch);
    const std::string reason = detail::write_new_file(scratch, contents, false);
    if (!reason.empty()) {
        std::error_code ignored;
        std::filesystem::remove(scratch, ignored);
        release_scratch(scratch);
        fail(target, reason);
    }
    output_step();
    return scratch;
}

void write_file_atomic(const std::filesystem::path& path, std::string_view contents) {
    const ScratchGuard guard;
    const std::filesystem::path temporary = write_scratch_file(path, contents);
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        const std::string reason = error.message();
        std::filesystem::remove(temporary, error);
        release_scratch(temporary);
        fail(path, reason);
    }
    release_scratch(temporary);
    output_step();
}

}  // namespace pide::gains
