// host_sim killed at every step of its output stage (tests/support/kill_points.hpp):
// the next run, or --repair, leaves the earlier or the new set in DIR, byte for byte,
// and no scratch folder; SIGINT and SIGTERM leave one of them at once, also on --paper.
#include <doctest/doctest.h>

#include <iostream>

#include "kill_points.hpp"

namespace {

using namespace pide_test::kill;

struct Layout {
    fs::path root, work;
    explicit Layout(const std::string& name) : root(scratch_root(name)), work(root / "out") {}
    ~Layout() {
        std::error_code ignored;
        fs::remove_all(root, ignored);
    }
    std::vector<std::string> host_sim(std::vector<std::string> args) const {
        args.insert(args.begin(), PIDE_KILL_HOST_SIM);
        args.push_back("--out");
        args.push_back(work.string());
        return args;
    }
    std::vector<std::string> run(const std::string& scenario, const std::string& t_end) const {
        return host_sim({"--config", std::string(PIDE_KILL_CONFIGS) + "/quick_case_i.conf", "--scenario", scenario,
                         "--t-end", t_end});
    }
    std::vector<std::string> sweep(const std::string& periods, const std::string& d1_offsets) const {
        return host_sim({"--sweep", "--config", std::string(PIDE_KILL_CONFIGS) + "/quick_case_i.conf", "--periods",
                         periods, "--d1-offsets", d1_offsets, "--d2-offsets", "0:0:1"});
    }
    Scenario scenario(const std::string& name, std::vector<std::vector<std::string>> earlier,
                      std::vector<std::string> killed) const {
        return {
            name, work, std::move(earlier), std::move(killed), 0, host_sim({"--repair"}), work / ".host_sim-journal"};
    }
};

void report(const std::string& name, const Tally& tally, std::size_t at_least) {
    std::cout << "host_sim kill points, " << name << ": " << tally.kill_points << " kills; checks left the earlier set "
              << tally.earlier_sets << " times, the new set " << tally.new_sets << " times\n";
    CHECK(tally.kill_points >= at_least);
    CHECK(tally.earlier_sets > 0);
    CHECK(tally.new_sets > 0);
}

}  // namespace

// The minimum counts below add up to 203; the walks take every step there is.
TEST_CASE("host_sim kill: a run's seven files over an earlier run's") {
    const Layout layout("host_run_run");
    report("run_over_run",
           walk_kill_points(
               layout.scenario("run_over_run", {layout.run("open", "0.2")}, layout.run("compensated", "0.3"))),
           84);
}

TEST_CASE("host_sim kill: a sweep over a sweep of two periods (its sweep_1.svg, sweep_2.svg removed)") {
    const Layout layout("host_sweep_sweep");
    report("sweep_over_sweep",
           walk_kill_points(layout.scenario("sweep_over_sweep", {layout.sweep("0.02,0.04", "0:0:1")},
                                            layout.sweep("0.02", "0:0.1:2"))),
           35);
}

TEST_CASE("host_sim kill: a first run into an empty folder") {
    const Layout layout("host_first");
    report("first_run", walk_kill_points(layout.scenario("first_run", {}, layout.run("open", "0.2"))), 84);
}

TEST_CASE("host_sim kill: SIGINT and SIGTERM at every step of a run leave the earlier or the new set") {
    const Layout layout("host_interrupt");
    const Tally tally =
        walk_interrupts(layout.scenario("interrupted", {layout.run("open", "0.2")}, layout.run("compensated", "0.3")));
    std::cout << "host_sim interrupts: " << tally.kill_points << " signals; the earlier set " << tally.earlier_sets
              << " times, the new set " << tally.new_sets << " times\n";
    CHECK(tally.kill_points >= 20);
    CHECK(tally.earlier_sets > 0);
    CHECK(tally.new_sets > 0);
}

TEST_CASE("host_sim kill: SIGINT on --paper while it writes, and during its commit") {
    const Layout layout("host_paper");
    fs::create_directories(layout.work);
    const std::vector<std::string> paper = layout.host_sim({"--paper", "--configs", PIDE_KILL_PAPER_CONFIGS});
    const fs::path log = layout.root / "paper.log";
    // While the runs write their folders: the folder stays empty, no scratch folder.
    const ChildRun writing = run_child(paper, 10, "INT", log);
    CHECK(writing.signalled);
    CHECK(writing.signal == SIGINT);
    CHECK(snapshot(layout.work).empty());
    run_to_end(paper, 0, log);
    const Snapshot complete = snapshot(layout.work);
    CHECK(complete.count("index.html") == 1);
    // A step of the commit (after every file and the journal): the commit ends first.
    fs::remove_all(layout.work);
    const ChildRun committing = run_child(paper, static_cast<long long>(complete.size()) * 2 + 20, "TERM", log);
    CHECK(committing.signalled);
    CHECK(committing.signal == SIGTERM);
    const Snapshot got = snapshot(layout.work);
    INFO("differs from the complete set in" << difference(got, complete));
    CHECK(got == complete);
}
