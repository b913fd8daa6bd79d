#include "pide/gains/scratch_files.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>

#include "pide/gains/interrupt_cleanup.hpp"
#include "pide/gains/output_steps.hpp"

namespace pide::gains {

namespace {

std::atomic<unsigned long> scratch_counter{0};

bool all_digits(std::string_view text) {
    return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool process_runs(long long pid) {
    if (pid <= 0 || pid > 0x7fffffffLL) return false;
    const auto id = static_cast<pid_t>(pid);
    if (id == ::getpid()) return false;  // this process: registered files are checked by the caller
    return ::kill(id, 0) == 0 || errno == EPERM;
}

}  // namespace

std::string scratch_tag() { return std::to_string(::getpid()) + "-" + std::to_string(scratch_counter++); }

bool is_abandoned_scratch(const std::filesystem::path& dir, const std::string& name, std::string_view prefix) {
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
    const std::string_view tag = std::string_view(name).substr(prefix.size());
    const std::size_t dash = tag.find('-');
    if (dash == std::string_view::npos || !all_digits(tag.substr(0, dash)) || !all_digits(tag.substr(dash + 1)))
        return false;
    if (dash > 10) return false;  // no process id has more digits
    const long long pid = std::stoll(std::string(tag.substr(0, dash)));
    return !process_runs(pid) && !is_registered_scratch(dir / name);
}

std::vector<std::string> remove_abandoned_scratch(const std::filesystem::path& dir,
                                                  const std::vector<std::string>& prefixes) {
    std::vector<std::string> removed;
    std::error_code error;
    const std::filesystem::path listed = dir.empty() ? std::filesystem::path(".") : dir;
    std::vector<std::string> names;
    for (std::filesystem::directory_iterator it(listed, error), end; !error && it != end; it.increment(error))
        names.push_back(it->path().filename().string());
    std::sort(names.begin(), names.end());
    const ScratchGuard guard;
    for (const std::string& name : names)
        for (const std::string& prefix : prefixes)
            if (is_abandoned_scratch(dir, name, prefix)) {
                std::error_code ignored;
                std::filesystem::remove_all(dir / name, ignored);
                output_step();
                removed.push_back(name);
                break;
            }
    return removed;
}

}  // namespace pide::gains
