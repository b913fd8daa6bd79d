#include "pide/gains/interrupt_cleanup.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <shared_mutex>
#include <thread>

namespace pide::gains {

namespace {

struct Registry {
    std::shared_mutex sections;  ///< shared: ScratchGuard; exclusive: the cleanup
    std::atomic<bool> interrupted{false};
    std::mutex paths_mutex;
    std::set<std::filesystem::path> paths;
};

Registry& registry() {
    static Registry instance;
    return instance;
}

thread_local int guard_depth = 0;

/// The registry's key: the absolute, normalized path (the same file however it was named).
std::filesystem::path key_of(const std::filesystem::path& path) {
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::absolute(path, error);
    return (error ? path : absolute).lexically_normal();
}

[[noreturn]] void wait_for_the_end() {
    for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

[[noreturn]] void clean_up_on_signal(sigset_t signals) {
    int signal_number = 0;
    while (::sigwait(&signals, &signal_number) != 0) {}
    Registry& r = registry();
    r.interrupted = true;
    r.sections.lock();
    {
        std::lock_guard lock(r.paths_mutex);
        for (const auto& path : r.paths) {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    }
    ::signal(signal_number, SIG_DFL);
    sigset_t own;
    sigemptyset(&own);
    sigaddset(&own, signal_number);
    ::pthread_sigmask(SIG_UNBLOCK, &own, nullptr);
    ::raise(signal_number);
    ::_exit(128 + signal_number);
}

}  // namespace

ScratchGuard::ScratchGuard() {
    if (guard_depth++ > 0) return;
    Registry& r = registry();
    if (r.interrupted) wait_for_the_end();
    r.sections.lock_shared();
}

ScratchGuard::~ScratchGuard() {
    if (--guard_depth > 0) return;
    Registry& r = registry();
    r.sections.unlock_shared();
    if (r.interrupted) wait_for_the_end();  // the cleanup thread stops the process by the signal
}

void register_scratch(const std::filesystem::path& path) {
    Registry& r = registry();
    std::lock_guard lock(r.paths_mutex);
    r.paths.insert(key_of(path));
}

void release_scratch(const std::filesystem::path& path) {
    Registry& r = registry();
    std::lock_guard lock(r.paths_mutex);
    r.paths.erase(key_of(path));
}

bool is_registered_scratch(const std::filesystem::path& path) {
    Registry& r = registry();
    std::lock_guard lock(r.paths_mutex);
    return r.paths.count(key_of(path)) != 0;
}

bool interrupt_received() { return registry().interrupted; }

void install_interrupt_cleanup() {
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    ::pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    registry();
    std::thread(clean_up_on_signal, signals).detach();
}

}  // namespace pide::gains
