// pide/gains/commit_journal.hpp - a set of output files replaces the earlier set as
// one change, also when the process is killed, in the manner of a database's redo log.
//
//     1. write   every new file as a scratch file beside its target
//     2. journal sync the scratch files; JOURNAL.tmp-<pid>-<n> -> rename -> JOURNAL:
//                the removals and the renames scratch -> target, in order (synced,
//                its folder synced)
//     3. apply   the removals, then the renames (creating the targets' folders)
//     4. forget  sync the folders, remove JOURNAL
//
// Before JOURNAL exists nothing in the earlier set has changed; once it exists every
// new file is complete (in its scratch file or already at its target), so the commit can
// always be finished: no state has the earlier set damaged and the new one incomplete.
// complete_interrupted_commit() (each tool's next run, and --repair) finishes a commit
// whose JOURNAL is there: a removal is redone, a rename whose scratch file still exists
// is redone, one whose scratch file is gone was done. Killed before step 2, only scratch
// files are left; remove_abandoned_scratch (scratch_files.hpp) takes them away.
//
// JOURNAL is text, one field a line, paths absolute with '\' and newline escaped:
//
//     pide output journal 1
//     remove  <target>            (any number)
//     rename  <scratch>  <target> (each on its own line after the keyword line)
//     end
//
// The whole commit runs in a ScratchGuard section (SIGINT/SIGTERM wait for its end),
// under a DirectoryLock on JOURNAL's folder that the caller holds: one commit or
// recovery at a time per folder, across processes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pide/gains/atomic_file.hpp"

namespace pide::gains {

struct FileRename {
    std::filesystem::path scratch, target;
};

struct CommitPlan {
    std::vector<std::filesystem::path> removals;  ///< earlier files the new set does not have
    std::vector<FileRename> renames;              ///< applied in this order, after the removals
};

/// A commit that failed after its journal was written: the new files are complete,
/// partly in place; the journal stays and the next run (or --repair) finishes it.
class IncompleteCommit : public OutputError {
public:
    using OutputError::OutputError;
};

/// An exclusive flock(2) on a folder, held while it lives (waits for another holder).
class DirectoryLock {
public:
    explicit DirectoryLock(const std::filesystem::path& dir);
    ~DirectoryLock();
    DirectoryLock(const DirectoryLock&) = delete;
    DirectoryLock& operator=(const DirectoryLock&) = delete;

private:
    int fd_ = -1;
};

/// Steps 2-4 above. OutputError before the journal is written (nothing changed),
/// IncompleteCommit after it; the scratch files are released from the interrupt cleanup
/// once the journal exists.
void commit_with_journal(const std::filesystem::path& journal, const CommitPlan& plan);

/// Finishes the commit JOURNAL records, if there is one; returns what was done, as a
/// sentence for the user ("completed the interrupted commit recorded in ...").
/// IncompleteCommit when it cannot (the journal stays).
std::optional<std::string> complete_interrupted_commit(const std::filesystem::path& journal);

}  // namespace pide::gains
