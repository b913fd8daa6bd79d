#include "pide/gains/commit_journal.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "file_sync.hpp"
#include "pide/gains/interrupt_cleanup.hpp"
#include "pide/gains/output_steps.hpp"

namespace pide::gains {

namespace fs = std::filesystem;

namespace {

constexpr const char* kJournalHeader = "pide output journal 1";

std::string escaped(const fs::path& path) {
    std::string text;
    for (char c : path.string()) {
        if (c == '\\')
            text += "\\\\";
        else if (c == '\n')
            text += "\\n";
        else
            text += c;
    }
    return text;
}

std::optional<fs::path> unescaped(const std::string& line) {
    std::string text;
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] != '\\') {
            text += line[i];
            continue;
        }
        if (++i == line.size()) return std::nullopt;
        if (line[i] == '\\')
            text += '\\';
        else if (line[i] == 'n')
            text += '\n';
        else
            return std::nullopt;
    }
    if (text.empty()) return std::nullopt;
    return fs::path(text);
}

fs::path absolute_path(const fs::path& path) {
    std::error_code error;
    fs::path absolute = fs::absolute(path, error);
    return error ? path : absolute;
}

std::string journal_text(const CommitPlan& plan) {
    std::string text = std::string(kJournalHeader) + "\n";
    for (const fs::path& removal : plan.removals) text += "remove\n" + escaped(absolute_path(removal)) + "\n";
    for (const FileRename& rename : plan.renames)
        text +=
            "rename\n" + escaped(absolute_path(rename.scratch)) + "\n" + escaped(absolute_path(rename.target)) + "\n";
    return text + "end\n";
}

[[noreturn]] void unreadable(const fs::path& journal, std::size_t line, const std::string& what) {
    throw IncompleteCommit("cannot complete the interrupted commit recorded in '" + journal.string() + "': line " +
                           std::to_string(line) + ": " + what +
                           "; the journal is left as it is (remove it to keep the files as they are)");
}

CommitPlan read_journal(const fs::path& journal) {
    std::ifstream in(journal, std::ios::binary);
    if (!in) unreadable(journal, 0, std::strerror(errno));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    if (lines.empty() || lines.front() != kJournalHeader) unreadable(journal, 1, "not a journal of this version");
    CommitPlan plan;
    std::size_t at = 1;
    auto path_at = [&](std::size_t index) {
        if (index >= lines.size()) unreadable(journal, index + 1, "ends early (no 'end' line)");
        const std::optional<fs::path> path = unescaped(lines[index]);
        if (!path) unreadable(journal, index + 1, "not a path");
        return *path;
    };
    for (;;) {
        if (at >= lines.size()) unreadable(journal, at + 1, "ends early (no 'end' line)");
        const std::string& keyword = lines[at];
        if (keyword == "end") break;
        if (keyword == "remove") {
            plan.removals.push_back(path_at(at + 1));
            at += 2;
        } else if (keyword == "rename") {
            plan.renames.push_back({path_at(at + 1), path_at(at + 2)});
            at += 3;
        } else {
            unreadable(journal, at + 1, "unknown entry '" + keyword + "'");
        }
    }
    return plan;
}

struct Applied {
    std::size_t removed = 0;
    std::size_t renamed = 0;
};

/// Step 3 and 4; idempotent, so that a recovery can run it again after a kill.
Applied apply(const fs::path& journal, const CommitPlan& plan) {
    Applied applied;
    std::set<fs::path> touched;
    auto incomplete = [&](const fs::path& path, const std::error_code& error) {
        throw IncompleteCommit("cannot write '" + path.string() + "': " + error.message() +
                               "; the commit recorded in '" + journal.string() +
                               "' is not finished (the new files are complete, in place or in their scratch "
                               "files): run again, or with --repair, to finish it");
    };
    for (const fs::path& removal : plan.removals) {
        std::error_code error;
        if (fs::remove(removal, error)) {
            ++applied.removed;
            output_step();
        }
        if (error) incomplete(removal, error);
        touched.insert(removal.parent_path());
    }
    for (const auto& [scratch, target] : plan.renames) {
        std::error_code error;
        if (!fs::exists(fs::symlink_status(scratch, error))) continue;  // renamed before the kill
        std::vector<fs::path> missing;
        for (fs::path folder = target.parent_path(); !folder.empty() && !fs::exists(fs::symlink_status(folder, error));
             folder = folder.parent_path())
            missing.push_back(folder);
        for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
            fs::create_directory(*it, error);
            if (error) incomplete(target, error);
            output_step();
            touched.insert(it->parent_path());
        }
        fs::rename(scratch, target, error);
        if (error) incomplete(target, error);
        ++applied.renamed;
        output_step();
        touched.insert(target.parent_path());
    }
    for (const fs::path& folder : touched) detail::sync_directory(folder);
    std::error_code error;
    fs::remove(journal, error);
    if (error) incomplete(journal, error);
    output_step();
    detail::sync_directory(journal.parent_path());
    return applied;
}

}  // namespace

DirectoryLock::DirectoryLock(const fs::path& dir) {
    fd_ = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0) throw OutputError("cannot write into '" + dir.string() + "': " + std::strerror(errno));
    while (::flock(fd_, LOCK_EX) != 0) {
        if (errno == EINTR) continue;
        const std::string reason = std::strerror(errno);
        ::close(fd_);
        throw OutputError("cannot lock '" + dir.string() + "' for writing: " + reason);
    }
}

DirectoryLock::~DirectoryLock() { ::close(fd_); }

void commit_with_journal(const fs::path& journal, const CommitPlan& plan) {
    const ScratchGuard guard;
    for (const FileRename& rename : plan.renames) detail::sync_file(rename.scratch);
    const fs::path temporary = scratch_path_beside(journal);
    register_scratch(temporary);
    const std::string reason = detail::write_new_file(temporary, journal_text(plan), true);
    std::error_code error;
    if (reason.empty()) {
        output_step();
        fs::rename(temporary, journal, error);
    }
    if (!reason.empty() || error) {
        fs::remove(temporary, error);
        release_scratch(temporary);
        throw OutputError("cannot write '" + journal.string() + "': " + (reason.empty() ? error.message() : reason) +
                          "; nothing was changed");
    }
    release_scratch(temporary);
    output_step();
    detail::sync_directory(journal.parent_path());
    for (const FileRename& rename : plan.renames) release_scratch(rename.scratch);
    apply(journal, plan);
}

std::optional<std::string> complete_interrupted_commit(const fs::path& journal) {
    std::error_code error;
    if (!fs::exists(fs::symlink_status(journal, error))) return std::nullopt;
    const ScratchGuard guard;
    const Applied applied = apply(journal, read_journal(journal));
    return "completed the interrupted commit recorded in '" + journal.string() + "' (" +
           std::to_string(applied.renamed) + " files moved into place, " + std::to_string(applied.removed) +
           " earlier files removed)";
}

}  // namespace pide::gains
