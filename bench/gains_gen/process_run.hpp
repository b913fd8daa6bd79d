// process_run.hpp - one run of a command as a child process, timed: posix_spawn with its
// standard output to /dev/null, wait4 for its exit; wall seconds from the spawn to the exit and
// the child's user + system CPU seconds.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

extern char** environ;

namespace pide::bench {

struct ProcessTime {
    double wall_seconds = 0.0;
    double cpu_seconds = 0.0;
};

/// Runs args[0] with arguments args; false when it did not start or did not exit with status 0.
inline bool run_process(std::vector<std::string> args, ProcessTime& time) {
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return false;
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) return false;
    time.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    time.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace pide::bench
