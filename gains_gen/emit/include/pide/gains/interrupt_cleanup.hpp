// pide/gains/interrupt_cleanup.hpp - SIGINT and SIGTERM remove the scratch files.
//
// install_interrupt_cleanup() (called by main() of gains_gen and host_sim, before any
// other thread starts) blocks both signals in every thread and starts one thread that
// waits for them. On a signal it
//
//     1. stops new ScratchGuard sections (they wait for the end of the process),
//     2. waits for the running ones (a file being written, a whole commit; a thread
//        leaving one then waits too, so the process never exits normally instead),
//     3. removes every registered scratch path (files, or folders with their contents),
//     4. restores the default action and re-raises the signal (the exit status says so).
//
// A commit runs inside one section, so a signal never cuts it: the new set is in place
// or the earlier set is untouched. SIGKILL cannot be caught; the commit journal
// (commit_journal.hpp) covers it. Without install_interrupt_cleanup() (the tests that
// run the commands in-process) the registry and the guard cost a lock and do nothing else.
#pragma once

#include <filesystem>

namespace pide::gains {

/// Holds off the interrupt cleanup while it lives; nested guards in one thread are one.
class ScratchGuard {
public:
    ScratchGuard();
    ~ScratchGuard();
    ScratchGuard(const ScratchGuard&) = delete;
    ScratchGuard& operator=(const ScratchGuard&) = delete;
};

/// A file or folder the interrupt cleanup removes, until release_scratch(path).
void register_scratch(const std::filesystem::path& path);
void release_scratch(const std::filesystem::path& path);
/// Whether this process registered path (and has not released it).
bool is_registered_scratch(const std::filesystem::path& path);

void install_interrupt_cleanup();

/// Whether the cleanup thread has received SIGINT or SIGTERM (it then waits for the
/// running sections and stops the process).
bool interrupt_received();

}  // namespace pide::gains
