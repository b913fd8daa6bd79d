#include "pide/host_sim/output_set.hpp"

#include <algorithm>
#include <set>
#include <system_error>
#include <utility>

#include "pide/gains/atomic_file.hpp"
#include "pide/gains/commit_journal.hpp"
#include "pide/gains/interrupt_cleanup.hpp"
#include "pide/gains/output_steps.hpp"
#include "pide/gains/scratch_files.hpp"

namespace pide::host_sim {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStagingPrefix = ".host_sim-new-";
constexpr const char* kJournalName = ".host_sim-journal";

[[noreturn]] void fail(const fs::path& path, const std::string& reason) {
    throw pide::gains::OutputError("cannot write '" + path.string() + "': " + reason);
}

}  // namespace

std::vector<std::string> repair_output_dir(const fs::path& dir) {
    std::vector<std::string> notes;
    std::error_code error;
    if (!fs::is_directory(dir, error)) return notes;
    const pide::gains::DirectoryLock lock(dir);
    if (auto completed = pide::gains::complete_interrupted_commit(dir / kJournalName)) notes.push_back(*completed);
    const std::vector<std::string> prefixes{kStagingPrefix, ".host_sim-old-", std::string(kJournalName) + ".tmp-"};
    for (const std::string& name : pide::gains::remove_abandoned_scratch(dir, prefixes))
        notes.push_back("removed '" + (dir / name).string() + "', left by a killed run");
    return notes;
}

OutputSet::OutputSet(fs::path dir, std::vector<std::string>* notes) : dir_(std::move(dir)) {
    pide::gains::create_output_directories(dir_, dir_);
    std::vector<std::string> repaired = repair_output_dir(dir_);
    if (notes) notes->insert(notes->end(), repaired.begin(), repaired.end());
    staging_ = dir_ / (kStagingPrefix + pide::gains::scratch_tag());
    const pide::gains::ScratchGuard guard;
    pide::gains::register_scratch(staging_);
    std::error_code error;
    fs::create_directory(staging_, error);
    if (error) {
        pide::gains::release_scratch(staging_);
        fail(dir_, error.message());
    }
    pide::gains::output_step();
}

OutputSet::~OutputSet() {
    if (keep_staging_) return;
    const pide::gains::ScratchGuard guard;
    std::error_code error;
    if (fs::remove_all(staging_, error) > 0) pide::gains::output_step();
    pide::gains::release_scratch(staging_);
}

void OutputSet::claim(std::function<bool(const std::string& file_name)> claims) {
    claims_.push_back(std::move(claims));
}

void OutputSet::commit() {
    std::error_code error;
    std::vector<fs::path> written;
    for (fs::recursive_directory_iterator it(staging_, error), end; !error && it != end; it.increment(error))
        if (it->is_regular_file()) written.push_back(fs::relative(it->path(), staging_));
    if (error) fail(staging_, error.message());
    std::sort(written.begin(), written.end());

    // Stale files of an earlier set of this kind, directly in DIR.
    std::vector<fs::path> stale;
    const std::set<fs::path> written_names(written.begin(), written.end());
    for (fs::directory_iterator it(dir_, error), end; !error && it != end; it.increment(error)) {
        const fs::path name = it->path().filename();
        const fs::file_status status = it->symlink_status();
        if (fs::is_directory(status) || written_names.count(name) != 0) continue;
        if (std::any_of(claims_.begin(), claims_.end(), [&](const auto& claims) { return claims(name.string()); }))
            stale.push_back(name);
    }
    if (error) fail(dir_, error.message());

    // Strings built by appending: GCC 12 -O3 reports a false -Wrestrict for "literal" + std::string&&.
    std::string untouched = "; ";
    untouched += dir_.string();
    untouched += " keeps its earlier files";
    auto quoted = [](const fs::path& path) {
        std::string text(1, '\'');
        text += path.string();
        text += '\'';
        return text;
    };
    for (const fs::path& relative : written) {
        for (fs::path folder = relative.parent_path(); !folder.empty(); folder = folder.parent_path()) {
            const fs::file_status status = fs::status(dir_ / folder, error);
            if (fs::exists(status) && !fs::is_directory(status))
                fail(dir_ / relative, quoted(dir_ / folder) + " is not a folder" + untouched);
        }
        if (fs::is_directory(fs::symlink_status(dir_ / relative, error)))
            fail(dir_ / relative, "a folder of that name is in the way" + untouched);
    }

    pide::gains::CommitPlan plan;
    for (const fs::path& name : stale) plan.removals.push_back(dir_ / name);
    for (const fs::path& relative : written) plan.renames.push_back({staging_ / relative, dir_ / relative});
    {
        const pide::gains::DirectoryLock lock(dir_);
        try {
            pide::gains::commit_with_journal(dir_ / kJournalName, plan);
        } catch (const pide::gains::IncompleteCommit&) {
            keep_staging_ = true;  // its files are the journal's to move
            pide::gains::release_scratch(staging_);
            throw;
        }
    }
    const pide::gains::ScratchGuard guard;
    if (fs::remove_all(staging_, error) > 0) pide::gains::output_step();  // its empty folders
    pide::gains::release_scratch(staging_);
}

}  // namespace pide::host_sim
