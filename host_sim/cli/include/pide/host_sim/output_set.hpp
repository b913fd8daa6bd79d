// pide/host_sim/output_set.hpp - the files of one result set (a run, a sweep, the paper's
// experiments) replace the earlier set in DIR together, also when host_sim is killed.
//
//     DIR/.host_sim-new-<pid>-<n>/   the new set, written there first (same relative names)
//     DIR/.host_sim-journal          the commit in progress (pide/gains/commit_journal.hpp)
//
// The constructor first finishes a commit that a killed host_sim left (its journal) and
// removes the scratch folders killed runs left (.host_sim-new-*, and .host_sim-old-* of
// earlier versions), under a lock on DIR; --repair does only that. commit() checks that
// every target can take a file (nothing there, or a file; its folders folders or
// nothing): when one cannot, DIR is untouched. Then, under the lock, it writes the
// journal, removes the earlier files the new set does not have, renames each new file
// into place and removes the journal. A set may claim names it does not write (the
// stale heatmaps of an earlier sweep over more periods): commit() removes them, so DIR
// never mixes two sets. The scratch folder is removed afterwards, by the destructor of a
// set that was never committed, and on SIGINT or SIGTERM (pide/gains/interrupt_cleanup.hpp).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace pide::host_sim {

/// Finishes an interrupted commit in dir and removes abandoned scratch folders; returns
/// a line for each thing done. pide::gains::OutputError when the commit cannot be finished.
std::vector<std::string> repair_output_dir(const std::filesystem::path& dir);

class OutputSet {
public:
    /// Creates DIR (and its parents), repairs it (notes: what repair_output_dir did) and
    /// makes the scratch folder; pide::gains::OutputError when it cannot.
    explicit OutputSet(std::filesystem::path dir, std::vector<std::string>* notes = nullptr);
    ~OutputSet();
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;

    /// Where the set is written, under the names it will have in DIR.
    const std::filesystem::path& staging() const { return staging_; }
    const std::filesystem::path& dir() const { return dir_; }

    /// Files directly in DIR whose name satisfies claims belong to the earlier set of
    /// this kind: commit() removes those the new set does not write.
    void claim(std::function<bool(const std::string& file_name)> claims);

    /// Moves the set into DIR (see above); throws pide::gains::OutputError.
    void commit();

private:
    std::filesystem::path dir_;
    std::filesystem::path staging_;
    std::vector<std::function<bool(const std::string&)>> claims_;
    bool keep_staging_ = false;  ///< a commit stopped after its journal: the next run finishes it
};

}  // namespace pide::host_sim
