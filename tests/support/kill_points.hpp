// Kill tests of the journaled output sets (pide/gains/commit_journal.hpp): a tool runs
// as a child process with the kill hook of pide/gains/output_steps.hpp set to each of
// its steps in turn, and the folder it writes is compared, file by file, with the two
// sets it may hold: the earlier set (made first) and the new set (the run not killed).
//
//     for N = 1, 2, ...:  earlier set -> run killed after step N -> state P
//         for M = 1, 2, ...:  P -> repair killed after step M -> repair -> earlier or new set
//         P -> repair -> the new set if P has the journal (or is the new set), else the earlier set
//         P -> the run again -> the new set
//     until the run finishes before step N (it then must leave the new set).
//
// "Earlier or new" is exact: the same relative names, the same bytes (but the times
// in gains_gen's report), nothing else (no scratch file, no journal). With SIGINT or
// SIGTERM instead of SIGKILL the tool must stop by that signal and leave the earlier or
// the new set at once, without a repair.
#pragma once

#include <doctest/doctest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace pide_test::kill {

namespace fs = std::filesystem;

/// A fresh folder, on tmpfs when there is one (the tools sync every file: a disk makes
/// hundreds of runs slow, and a kill does not depend on the disk).
inline fs::path scratch_root(const std::string& name) {
    static const unsigned long long token =
        (static_cast<unsigned long long>(std::random_device{}()) << 32) ^ std::random_device{}();
    static std::atomic<unsigned> counter{0};
    std::error_code error;
    const fs::path base = fs::is_directory("/dev/shm", error) && ::access("/dev/shm", W_OK) == 0
                              ? fs::path("/dev/shm")
                              : fs::temp_directory_path();
    const fs::path root = base / ("pide_kill_" + name + "_" + std::to_string(token) + "_" + std::to_string(counter++));
    fs::remove_all(root);
    fs::create_directories(root);
    return root;
}

struct ChildRun {
    bool signalled = false;
    int signal = 0;
    int exit_code = -1;
    std::string output;  ///< stdout and stderr
};

/// Runs argv (argv[0] a path) with PIDE_TEST_KILL_AFTER_STEP=kill_after (0: unset) and
/// PIDE_TEST_KILL_SIGNAL=signal_name; its output goes to log.
inline ChildRun run_child(const std::vector<std::string>& argv, long long kill_after, const std::string& signal_name,
                          const fs::path& log) {
    std::vector<std::string> environment;
    std::string asan_options = "ASAN_OPTIONS=detect_leaks=0";
    for (char** entry = environ; *entry != nullptr; ++entry) {
        if (std::strncmp(*entry, "ASAN_OPTIONS=", 13) == 0)
            asan_options = std::string(*entry) + ":detect_leaks=0";
        else if (std::strncmp(*entry, "PIDE_TEST_KILL_", 15) != 0)
            environment.emplace_back(*entry);
    }
    // The sanitize preset runs these hundreds of children: the leak check at exit (which
    // stops the process's threads to scan it) would dominate them; the same code paths are
    // leak-checked in-process by the output-set tests.
    environment.push_back(asan_options);
    if (kill_after > 0) {
        environment.push_back("PIDE_TEST_KILL_AFTER_STEP=" + std::to_string(kill_after));
        environment.push_back("PIDE_TEST_KILL_SIGNAL=" + signal_name);
    }
    std::vector<char*> env_pointers, arg_pointers;
    for (std::string& entry : environment) env_pointers.push_back(entry.data());
    env_pointers.push_back(nullptr);
    std::vector<std::string> args = argv;
    for (std::string& arg : args) arg_pointers.push_back(arg.data());
    arg_pointers.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = 0;
    const int spawned =
        ::posix_spawn(&pid, args[0].c_str(), &actions, nullptr, arg_pointers.data(), env_pointers.data());
    posix_spawn_file_actions_destroy(&actions);
    REQUIRE_MESSAGE(spawned == 0, "cannot start " << args[0] << ": " << std::strerror(spawned));
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    ChildRun run;
    run.signalled = WIFSIGNALED(status);
    run.signal = run.signalled ? WTERMSIG(status) : 0;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(log, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    run.output = text.str();
    return run;
}

/// A folder's files: relative path -> bytes. Folders are not listed: a folder that a
/// run made for its outputs before it was killed may stay, empty.
using Snapshot = std::map<std::string, std::string>;

/// The bytes of a file as compared: gains_gen's report.json with its times
/// ("solve_seconds", "filter_seconds", "history_seconds") blanked, the values that differ between two runs.
inline std::string compared_bytes(const fs::path& path, std::string bytes) {
    if (path.filename() != "report.json") return bytes;
    for (const std::string key : {"\"solve_seconds\": ", "\"filter_seconds\": ", "\"history_seconds\": "}) {
        const std::size_t at = bytes.find(key);
        if (at == std::string::npos) continue;
        const std::size_t end = bytes.find_first_of(",\n}", at + key.size());
        bytes.replace(at + key.size(), end - at - key.size(), "t");
    }
    return bytes;
}

inline Snapshot snapshot(const fs::path& dir) {
    Snapshot contents;
    if (!fs::exists(dir)) return contents;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        const std::string name = entry.path().lexically_relative(dir).generic_string();
        if (entry.is_directory()) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        contents[name] = compared_bytes(entry.path(), text.str());
    }
    return contents;
}

inline void restore(const fs::path& dir, const Snapshot& contents) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& [name, bytes] : contents) {
        fs::create_directories((dir / name).parent_path());
        std::ofstream(dir / name, std::ios::binary) << bytes;
    }
}

/// The names that differ between two snapshots, for messages.
inline std::string difference(const Snapshot& got, const Snapshot& want) {
    std::string text;
    for (const auto& [name, bytes] : got)
        if (!want.count(name))
            text += " +" + name;
        else if (want.at(name) != bytes)
            text += " ~" + name;
    for (const auto& [name, bytes] : want)
        if (!got.count(name)) text += " -" + name;
    return text.empty() ? " (none)" : text;
}

struct Scenario {
    std::string name;
    fs::path work;                                  ///< the folder the outputs are in
    std::vector<std::vector<std::string>> earlier;  ///< the runs that make the earlier set
    std::vector<std::string> run;                   ///< the run that is killed
    int run_exit = 0;                               ///< its exit code when not killed
    std::vector<std::string> repair;                ///< the tool's --repair for these outputs
    fs::path journal;                               ///< where the run's journal is
};

struct Tally {
    std::size_t kill_points = 0;   ///< kills delivered
    std::size_t earlier_sets = 0;  ///< outcomes equal to the earlier set
    std::size_t new_sets = 0;      ///< outcomes equal to the new set
    Snapshot earlier, fresh;       ///< the two sets
};

inline void run_to_end(const std::vector<std::string>& argv, int expected_exit, const fs::path& log) {
    const ChildRun run = run_child(argv, 0, "KILL", log);
    REQUIRE_MESSAGE((!run.signalled && run.exit_code == expected_exit), argv[0] << " exited " << run.exit_code
                                                                                << " (signal " << run.signal << "):\n"
                                                                                << run.output);
}

/// The two sets of a scenario, made from a fresh work folder.
inline void make_sets(const Scenario& scenario, const fs::path& log, Tally& tally) {
    fs::remove_all(scenario.work);
    fs::create_directories(scenario.work);
    for (const auto& argv : scenario.earlier) run_to_end(argv, 0, log);
    tally.earlier = snapshot(scenario.work);
    run_to_end(scenario.run, scenario.run_exit, log);
    tally.fresh = snapshot(scenario.work);
    REQUIRE_MESSAGE(tally.earlier != tally.fresh, scenario.name << ": the run does not change the set");
}

inline void check_set(const Scenario& scenario, const std::string& when, const Snapshot& want, Tally& tally) {
    const Snapshot got = snapshot(scenario.work);
    const std::string which = &want == &tally.fresh ? "new" : "earlier";
    INFO(scenario.name << ", " << when << ": differs from the " << which << " set in" << difference(got, want));
    CHECK(got == want);
    if (got == tally.earlier) ++tally.earlier_sets;
    if (got == tally.fresh) ++tally.new_sets;
}

/// The SIGKILL walk of the header comment.
inline Tally walk_kill_points(const Scenario& scenario) {
    Tally tally;
    const fs::path log = scenario.work.parent_path() / (scenario.name + ".log");
    make_sets(scenario, log, tally);
    for (long long n = 1;; ++n) {
        REQUIRE_MESSAGE(n < 100000, scenario.name << ": the run never finishes");
        restore(scenario.work, tally.earlier);
        const ChildRun killed = run_child(scenario.run, n, "KILL", log);
        if (!killed.signalled) {
            CHECK_MESSAGE(killed.exit_code == scenario.run_exit, scenario.name << ": " << killed.output);
            check_set(scenario, "a run past its last step", tally.fresh, tally);
            break;
        }
        REQUIRE(killed.signal == SIGKILL);
        ++tally.kill_points;
        const Snapshot after_kill = snapshot(scenario.work);
        // The journal decides; without it the commit is before its journal, or done.
        const bool decided = fs::exists(scenario.journal) || after_kill == tally.fresh;
        const Snapshot& expected = decided ? tally.fresh : tally.earlier;
        const std::string at = "killed after step " + std::to_string(n);
        for (long long m = 1;; ++m) {
            restore(scenario.work, after_kill);
            const ChildRun repair = run_child(scenario.repair, m, "KILL", log);
            if (!repair.signalled) {
                CHECK_MESSAGE(repair.exit_code == 0, scenario.name << ": " << repair.output);
                check_set(scenario, at + ", repaired", expected, tally);
                break;
            }
            ++tally.kill_points;
            run_to_end(scenario.repair, 0, log);
            check_set(scenario, at + ", repair killed after step " + std::to_string(m) + ", repaired", expected, tally);
        }
        restore(scenario.work, after_kill);
        const ChildRun again = run_child(scenario.run, 0, "KILL", log);
        CHECK_MESSAGE((!again.signalled && again.exit_code == scenario.run_exit),
                      scenario.name << ": " << again.output);
        check_set(scenario, at + ", run again", tally.fresh, tally);
    }
    return tally;
}

/// The SIGINT / SIGTERM walk: each step in turn, the signals alternating.
inline Tally walk_interrupts(const Scenario& scenario) {
    Tally tally;
    const fs::path log = scenario.work.parent_path() / (scenario.name + ".log");
    make_sets(scenario, log, tally);
    for (long long n = 1;; ++n) {
        REQUIRE_MESSAGE(n < 100000, scenario.name << ": the run never finishes");
        restore(scenario.work, tally.earlier);
        const bool interrupt = n % 2 == 1;
        const ChildRun stopped = run_child(scenario.run, n, interrupt ? "INT" : "TERM", log);
        if (!stopped.signalled) {
            CHECK_MESSAGE(stopped.exit_code == scenario.run_exit, scenario.name << ": " << stopped.output);
            break;
        }
        CHECK(stopped.signal == (interrupt ? SIGINT : SIGTERM));
        ++tally.kill_points;
        const Snapshot got = snapshot(scenario.work);
        INFO(scenario.name << ", " << (interrupt ? "SIGINT" : "SIGTERM") << " after step " << n
                           << ": differs from the earlier set in" << difference(got, tally.earlier)
                           << " and from the new set in" << difference(got, tally.fresh));
        CHECK((got == tally.earlier || got == tally.fresh));
        if (got == tally.earlier) ++tally.earlier_sets;
        if (got == tally.fresh) ++tally.new_sets;
    }
    return tally;
}

}  // namespace pide_test::kill
