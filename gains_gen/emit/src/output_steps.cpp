#include "pide/gains/output_steps.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "pide/gains/interrupt_cleanup.hpp"

namespace pide::gains {

namespace {

struct KillHook {
    long long after_step = 0;  ///< 0: off
    int signal = SIGKILL;
};

KillHook read_kill_hook() {
    KillHook hook;
    if (const char* after = std::getenv("PIDE_TEST_KILL_AFTER_STEP")) {
        char* end = nullptr;
        const long long n = std::strtoll(after, &end, 10);
        if (end != after && *end == '\0' && n > 0) hook.after_step = n;
    }
    if (const char* name = std::getenv("PIDE_TEST_KILL_SIGNAL")) {
        if (std::strcmp(name, "INT") == 0) hook.signal = SIGINT;
        if (std::strcmp(name, "TERM") == 0) hook.signal = SIGTERM;
    }
    return hook;
}

std::atomic<long long> steps_taken{0};

}  // namespace

void output_step() {
    static const KillHook hook = read_kill_hook();
    if (++steps_taken != hook.after_step) return;
    ::kill(::getpid(), hook.signal);
    // SIGINT, SIGTERM go to the cleanup thread: wait until it has them, so that the
    // process stops at the end of this section, not some steps later.
    for (int waited_ms = 0; waited_ms < 5000 && !interrupt_received(); ++waited_ms)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

}  // namespace pide::gains
