// pide/cli/output_set.hpp - the files of one result set (a run, a sweep, the paper's
// experiments) replace the earlier set in DIR together, or not at all.
//
//     DIR/.host_sim-new-<pid>-<n>/   the new set, written there first (same relative names)
//     DIR/.host_sim-old-<pid>-<n>/   the files it replaces, moved aside during commit()
//
// commit() first checks that every target can take a file (nothing there, or a
// file; its folders folders or nothing), then moves the earlier files aside and
// the new ones in, one rename each. When a check or a rename fails, the moves are
// undone and OutputError names the file: DIR holds the earlier set, untouched.
// A set may claim names it does not write (the stale heatmaps of an earlier sweep
// over more periods): commit() moves them aside with the earlier set, so DIR never
// mixes two sets. Both scratch folders are removed afterwards, and by the
// destructor of a set that was never committed; a killed process leaves its
// scratch folder behind, and DIR's files as they were.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace pide::cli {

class OutputSet {
public:
    /// Creates DIR (and its parents) and the scratch folder; pide::gains::OutputError when it cannot.
    explicit OutputSet(std::filesystem::path dir);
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
    std::filesystem::path aside_;
    std::vector<std::function<bool(const std::string&)>> claims_;
    bool keep_aside_ = false;  ///< a failed commit could not put every earlier file back
};

}  // namespace pide::cli
