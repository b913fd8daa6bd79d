// gains_gen's outputs as one set (pide/gains/commit_journal.hpp), run in-process: a
// --csv folder holds one feedback kind's files, a journal left by a killed run is
// finished by the next run, and a dangling link in an output's way is named as such.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include "cli_run.hpp"
#include "pide/gains/commit_journal.hpp"

namespace {

using namespace pide_test;

const std::string kOutletPlant =
    "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 0.5\nD2 = 0.3\nperiod = 0.05\ngrid = 40\n"
    "feedback = outlet\nfilter_tolerance = 0.01\n";
const std::string kStatePlant = "c = 0\n" + kQuickPlant;

}  // namespace

TEST_CASE("gains_gen output sets: a --csv folder holds the files of the last run's feedback kind only") {
    Scratch scratch("pide_gains_csv_kinds");
    write_bytes(scratch / "state.conf", kStatePlant);
    write_bytes(scratch / "outlet.conf", kOutletPlant);
    const std::vector<std::string> outputs{"--out", scratch / "g.hpp", "--csv", scratch / "csv"};
    auto run = [&](const std::string& config) {
        std::vector<std::string> args{"--config", scratch / config};
        args.insert(args.end(), outputs.begin(), outputs.end());
        const CliRun done = run_gains_gen(args);
        INFO(done.err);
        REQUIRE(done.exit_code == 0);
        return entries(scratch.path / "csv");
    };
    const std::set<std::string> state{"G1.csv", "J.csv", "J0.csv", "J1.csv", "K.csv"};
    const std::set<std::string> outlet{"J.csv", "K.csv", "KU.csv", "KY.csv", "P.csv", "P1.csv"};
    CHECK(run("state.conf") == state);
    CHECK(run("outlet.conf") == outlet);
    CHECK(run("state.conf") == state);
    CHECK(entries(scratch.path) == std::set<std::string>{"state.conf", "outlet.conf", "g.hpp", "csv", "csv/G1.csv",
                                                         "csv/J.csv", "csv/J0.csv", "csv/J1.csv", "csv/K.csv"});
}

TEST_CASE("gains_gen output sets: the next run finishes a commit a killed run left, then writes its own") {
    Scratch scratch("pide_gains_journal_next_run");
    write_bytes(scratch / "state.conf", kStatePlant);
    // A killed run's state: its journal, the header renamed, the report still in its scratch file.
    write_bytes(scratch / "r.json.tmp-1-0", "{\"killed\": true}\n");
    write_bytes(scratch / "g.hpp", "// the killed run's header\n");
    const fs::path journal = scratch.path / "g.hpp.journal";
    write_bytes(journal, "pide output journal 1\nrename\n" + scratch / "r.json.tmp-1-0" + "\n" + scratch / "r.json" +
                             "\nrename\n" + scratch / "g.hpp.tmp-1-1" + "\n" + scratch / "g.hpp" + "\nend\n");
    const CliRun repaired = run_gains_gen({"--repair", "--out", scratch / "g.hpp", "--report", scratch / "r.json"});
    CHECK(repaired.exit_code == 0);
    CHECK(contains(repaired.out, "completed the interrupted commit recorded in '" + journal.string() +
                                     "' (1 files moved into place, 0 earlier files removed)"));
    CHECK(read_bytes(scratch.path / "r.json") == "{\"killed\": true}\n");
    CHECK(entries(scratch.path) == std::set<std::string>{"state.conf", "g.hpp", "r.json"});
    // A scratch file of a process that no longer runs (pid 1 runs: a dead one is a reaped child).
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    write_bytes(scratch / ("g.hpp.tmp-" + std::to_string(child) + "-0"), "partial");
    write_bytes(scratch / "g.hpp.tmp-1-0", "a scratch name of a process that runs");
    const CliRun next = run_gains_gen({"--config", scratch / "state.conf", "--out", scratch / "g.hpp"});
    CHECK(next.exit_code == 0);
    CHECK(contains(next.out, "gains_gen: recovered: removed the scratch file '" + scratch / "g.hpp.tmp-" +
                                 std::to_string(child) + "-0' of a killed run"));
    CHECK(entries(scratch.path) == std::set<std::string>{"state.conf", "g.hpp", "g.hpp.tmp-1-0", "r.json"});
    CHECK(contains(read_bytes(scratch.path / "g.hpp"), "config_digest"));
}

TEST_CASE("gains_gen output sets: a journal that is not one is reported and kept, nothing else changes") {
    Scratch scratch("pide_gains_bad_journal");
    write_bytes(scratch / "state.conf", kStatePlant);
    write_bytes(scratch / "g.hpp", "// earlier\n");
    write_bytes(scratch / "g.hpp.journal", "pide output journal 1\nrename\n" + scratch / "x" + "\n");
    const CliRun run = run_gains_gen({"--config", scratch / "state.conf", "--out", scratch / "g.hpp"});
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err, "cannot complete the interrupted commit recorded in '" + scratch / "g.hpp.journal" +
                                "': line 4: ends early (no 'end' line)"));
    CHECK(read_bytes(scratch.path / "g.hpp") == "// earlier\n");
    CHECK(entries(scratch.path) == std::set<std::string>{"state.conf", "g.hpp", "g.hpp.journal"});
}

TEST_CASE("gains_gen output sets: a journal round-trips paths with a newline and a backslash") {
    Scratch scratch("pide_gains_journal_paths");
    const fs::path odd = scratch.path / "odd\nname\\x.hpp";
    const fs::path scratch_file = scratch.path / "odd scratch";
    write_bytes(scratch_file, "new");
    write_bytes(scratch.path / "stale\\one", "old");
    pide::gains::CommitPlan plan;
    plan.removals.push_back(scratch.path / "stale\\one");
    plan.renames.push_back({scratch_file, odd});
    const fs::path journal = scratch.path / "j";
    {
        const pide::gains::DirectoryLock lock(scratch.path);
        pide::gains::commit_with_journal(journal, plan);
    }
    CHECK(read_bytes(odd) == "new");
    CHECK(entries(scratch.path) == std::set<std::string>{odd.filename().string()});
    // The same journal, written again by hand, finishes the same way when read back.
    write_bytes(scratch_file, "newer");
    write_bytes(journal, "pide output journal 1\nrename\n" + (scratch.path / "odd scratch").string() + "\n" +
                             scratch.path.string() + "/odd\\nname\\\\x.hpp\nend\n");
    CHECK(pide::gains::complete_interrupted_commit(journal).has_value());
    CHECK(read_bytes(odd) == "newer");
    CHECK_FALSE(pide::gains::complete_interrupted_commit(journal).has_value());
}

TEST_CASE("gains_gen output sets: a dangling link as the --csv folder or an output's folder is named as such") {
    Scratch scratch("pide_gains_dangling");
    write_bytes(scratch / "state.conf", kStatePlant);
    fs::create_symlink(scratch.path / "missing", scratch.path / "dangling");
    const CliRun csv =
        run_gains_gen({"--config", scratch / "state.conf", "--out", scratch / "g.hpp", "--csv", scratch / "dangling"});
    CHECK(csv.exit_code == 2);
    CHECK(contains(csv.err, "option '--csv': cannot write '" + scratch / "dangling/J1.csv" + "': '" +
                                scratch / "dangling" + "' is a symbolic link to '" + scratch / "missing" +
                                "', which does not exist"));
    CHECK_FALSE(contains(csv.err, "File exists"));
    const CliRun report = run_gains_gen(
        {"--config", scratch / "state.conf", "--out", scratch / "g.hpp", "--report", scratch / "dangling/sub/r.json"});
    CHECK(report.exit_code == 2);
    CHECK(contains(report.err, "option '--report': cannot write '" + scratch / "dangling/sub/r.json" + "': '" +
                                   scratch / "dangling" + "' is a symbolic link"));
    CHECK(entries(scratch.path) == std::set<std::string>{"state.conf", "dangling"});
}

TEST_CASE("gains_gen output sets: a rename that fails after the journal keeps the journal, and the next try finishes") {
    Scratch scratch("pide_gains_incomplete_commit");
    write_bytes(scratch / "first.tmp", "first");
    write_bytes(scratch / "second.tmp", "second");
    write_bytes(scratch / "blocker", "a file where the second target needs a folder");
    pide::gains::CommitPlan plan;
    plan.renames = {{scratch.path / "first.tmp", scratch.path / "first"},
                    {scratch.path / "second.tmp", scratch.path / "blocker" / "second"}};
    const fs::path journal = scratch.path / "j";
    try {
        pide::gains::commit_with_journal(journal, plan);
        FAIL("no error");
    } catch (const pide::gains::IncompleteCommit& error) {
        CHECK(contains(error.what(), "cannot write '" + scratch / "blocker/second" + "'"));
        CHECK(contains(error.what(), "the commit recorded in '" + journal.string() + "' is not finished"));
    }
    CHECK(entries(scratch.path) == std::set<std::string>{"blocker", "first", "j", "second.tmp"});
    fs::remove(scratch.path / "blocker");
    const auto completed = pide::gains::complete_interrupted_commit(journal);
    REQUIRE(completed.has_value());
    CHECK(contains(*completed, "(1 files moved into place, 0 earlier files removed)"));
    CHECK(read_bytes(scratch.path / "blocker" / "second") == "second");
    CHECK(entries(scratch.path) == std::set<std::string>{"blocker", "blocker/second", "first"});
}
