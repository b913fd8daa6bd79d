#include "pide/cli/output_set.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <set>
#include <system_error>
#include <utility>

#include "pide/gains/atomic_file.hpp"

namespace pide::cli {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned long> scratch_counter{0};

std::string scratch_suffix() {
    return std::to_string(::getpid()) + "-" + std::to_string(scratch_counter++);
}

[[noreturn]] void fail(const fs::path& path, const std::string& reason) {
    throw pide::gains::OutputError("cannot write '" + path.string() + "': " + reason);
}

bool is_there(const fs::path& path) {
    std::error_code error;
    return fs::exists(fs::symlink_status(path, error));
}

}  // namespace

OutputSet::OutputSet(fs::path dir) : dir_(std::move(dir)) {
    std::error_code error;
    fs::create_directories(dir_, error);
    if (error) fail(dir_, error.message());
    const std::string suffix = scratch_suffix();
    staging_ = dir_ / (".host_sim-new-" + suffix);
    aside_ = dir_ / (".host_sim-old-" + suffix);
    fs::create_directory(staging_, error);
    if (error) fail(dir_, error.message());
}

OutputSet::~OutputSet() {
    std::error_code error;
    fs::remove_all(staging_, error);
    if (!keep_aside_) fs::remove_all(aside_, error);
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

    struct Move {
        fs::path from, to;
    };
    std::vector<Move> moves;
    std::vector<fs::path> created;  // folders made for the moves, innermost last
    const auto make_parents = [&](const fs::path& path) {
        std::vector<fs::path> missing;
        for (fs::path folder = path.parent_path(); !folder.empty() && !is_there(folder); folder = folder.parent_path())
            missing.push_back(folder);
        for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
            if (!fs::create_directory(*it, error) && error) return false;
            created.push_back(*it);
        }
        return true;
    };
    const auto move = [&](const fs::path& from, const fs::path& to) {
        if (!make_parents(to)) return false;
        fs::rename(from, to, error);
        if (error) return false;
        moves.push_back({from, to});
        return true;
    };
    const auto undo = [&](const fs::path& failed) {
        const std::string reason = error.message();
        std::size_t lost = 0;
        for (auto it = moves.rbegin(); it != moves.rend(); ++it) {
            std::error_code back;
            fs::rename(it->to, it->from, back);
            if (back) ++lost;
        }
        for (auto it = created.rbegin(); it != created.rend(); ++it) {
            std::error_code ignored;
            fs::remove(*it, ignored);  // only when empty
        }
        if (lost == 0) fail(failed, reason + untouched);
        keep_aside_ = true;
        fail(failed, reason + "; " + std::to_string(lost) + " earlier files could not be put back, they are in " +
                         aside_.string());
    };

    for (const std::vector<fs::path>* names : {&written, &stale})
        for (const fs::path& relative : *names)
            if (is_there(dir_ / relative) && !move(dir_ / relative, aside_ / relative)) undo(dir_ / relative);
    for (const fs::path& relative : written)
        if (!move(staging_ / relative, dir_ / relative)) undo(dir_ / relative);
    fs::remove_all(aside_, error);
    fs::remove_all(staging_, error);
}

}  // namespace pide::cli
