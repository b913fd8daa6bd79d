// gains_gen killed at every step of its output stage (tests/support/kill_points.hpp):
// the next run, or --repair, leaves the earlier or the new set, byte for byte, and no
// scratch file; SIGINT and SIGTERM leave one of them at once. Each scenario's two sets
// are kept in PIDE_KILL_SETS_DIR for gains_gen_kill_compile, which compiles them, and
// one set mixed on purpose (the new header, the earlier C interface), which must not.
#include <doctest/doctest.h>

#include <iostream>

#include "kill_points.hpp"

namespace {

using namespace pide_test::kill;

const char* const kStateA =
    "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\ngrid = 40\n";
const char* const kStateB =
    "c = sin(pi * x)\nf = 0.5 * exp(x * y)\nD1 = 0.5\nD2 = 1\nperiod = 0.1\nsensors = 6\ngrid = 40\n";
const char* const kOutlet =
    "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 0.5\nD2 = 0.3\nperiod = 0.05\ngrid = 40\n"
    "feedback = outlet\nfilter_tolerance = 0.01\n";
const char* const kBroken = "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1\nperiod = 0.1\nsensors = 11\n";

struct Layout {
    fs::path root, work;
    explicit Layout(const std::string& name) : root(scratch_root(name)), work(root / "out") {
        for (const auto& [file, text] :
             {std::pair{"a.conf", kStateA}, {"b.conf", kStateB}, {"outlet.conf", kOutlet}, {"broken.conf", kBroken}})
            std::ofstream(root / file) << text;
    }
    ~Layout() {
        std::error_code ignored;
        fs::remove_all(root, ignored);
    }
    /// header only; + report and CSV; + the C interface
    enum class Set { header, tables, all };
    std::vector<std::string> outputs(Set set) const {
        std::vector<std::string> args{"--out", (work / "gains.hpp").string()};
        if (set == Set::header) return args;
        for (const std::string& arg :
             {std::string("--csv"), (work / "csv").string(), std::string("--report"), (work / "report.json").string()})
            args.push_back(arg);
        if (set == Set::all)
            for (const std::string& arg : {std::string("--c-header"), (work / "plant.h").string(),
                                           std::string("--c-source"), (work / "plant.cpp").string()})
                args.push_back(arg);
        return args;
    }
    std::vector<std::string> run(const std::string& config, Set set) const {
        std::vector<std::string> args{PIDE_KILL_GAINS_GEN, "--config", (root / config).string()};
        for (const std::string& arg : outputs(set)) args.push_back(arg);
        return args;
    }
    std::vector<std::string> repair(Set set) const {
        std::vector<std::string> args{PIDE_KILL_GAINS_GEN, "--repair"};
        for (const std::string& arg : outputs(set)) args.push_back(arg);
        return args;
    }
    Scenario scenario(const std::string& name, std::vector<std::vector<std::string>> earlier,
                      std::vector<std::string> killed, int exit_code, Set set) const {
        return {name, work, std::move(earlier), std::move(killed), exit_code, repair(set), work / "gains.hpp.journal"};
    }
};

using Set = Layout::Set;

/// Keeps a set for gains_gen_kill_compile: its files, and controller.cpp instantiating
/// the controller of its header (plant.cpp, when there, compiles the C interface).
void keep_set(const std::string& name, const Snapshot& set) {
    if (!set.count("gains.hpp")) return;
    const fs::path dir = fs::path(PIDE_KILL_SETS_DIR) / name;
    restore(dir, set);
    const bool outlet = set.at("gains.hpp").find("feedback = ::pide::Feedback::outlet") != std::string::npos;
    std::ofstream(dir / "controller.cpp")
        << "#include \"gains.hpp\"\n"
        << (outlet
                ? "#include \"pide/outlet_controller.hpp\"\ntemplate class pide::OutletController<pide_gains::Gains>;\n"
                : "#include \"pide/controller.hpp\"\ntemplate class pide::Controller<pide_gains::Gains>;\n");
}

void report(const std::string& name, const Tally& tally, std::size_t at_least) {
    std::cout << "gains_gen kill points, " << name << ": " << tally.kill_points
              << " kills; checks left the earlier set " << tally.earlier_sets << " times, the new set "
              << tally.new_sets << " times\n";
    CHECK(tally.kill_points >= at_least);
    keep_set(name + "_earlier", tally.earlier);
    keep_set(name + "_new", tally.fresh);
}

}  // namespace

// The minimum counts below add up to 200; the walks take every step there is.
TEST_CASE("gains_gen kill: a state-feedback set with CSV, report and C interface over another") {
    const Layout layout("gains_state_state");
    const Tally tally = walk_kill_points(layout.scenario("state_over_state", {layout.run("a.conf", Set::all)},
                                                         layout.run("b.conf", Set::all), 0, Set::all));
    report("state_over_state", tally, 80);
}

TEST_CASE("gains_gen kill: an outlet-feedback set over a state-feedback set (its J1, G1, J0 removed)") {
    const Layout layout("gains_state_outlet");
    const Tally tally = walk_kill_points(layout.scenario("outlet_over_state", {layout.run("a.conf", Set::tables)},
                                                         layout.run("outlet.conf", Set::tables), 0, Set::tables));
    report("outlet_over_state", tally, 100);
}

TEST_CASE("gains_gen kill: a failing run removing the earlier set, and a first set") {
    const Layout failing("gains_failing");
    const Tally removed = walk_kill_points(failing.scenario("failed_over_state", {failing.run("a.conf", Set::all)},
                                                            failing.run("broken.conf", Set::all), 2, Set::all));
    report("failed_over_state", removed, 15);
    const Layout first("gains_first");
    const Tally created =
        walk_kill_points(first.scenario("first_set", {}, first.run("b.conf", Set::header), 0, Set::header));
    report("first_set", created, 5);
}

TEST_CASE("gains_gen kill: SIGINT and SIGTERM at every step leave the earlier or the new set, no scratch file") {
    const Layout layout("gains_interrupt");
    const Tally tally = walk_interrupts(
        layout.scenario("interrupted", {layout.run("a.conf", Set::all)}, layout.run("b.conf", Set::all), 0, Set::all));
    std::cout << "gains_gen interrupts: " << tally.kill_points << " signals; the earlier set " << tally.earlier_sets
              << " times, the new set " << tally.new_sets << " times\n";
    CHECK(tally.kill_points >= 20);
    CHECK(tally.earlier_sets > 0);
    CHECK(tally.new_sets > 0);
}

TEST_CASE("gains_gen kill: a set mixed on purpose is kept for the compile check to refuse") {
    const Layout layout("gains_mixed");
    fs::create_directories(layout.work);
    const std::vector<std::string> make_a = layout.run("a.conf", Set::all), make_b = layout.run("b.conf", Set::all);
    run_to_end(make_a, 0, layout.root / "mixed.log");
    const Snapshot a = snapshot(layout.work);
    run_to_end(make_b, 0, layout.root / "mixed.log");
    Snapshot mixed = a;
    mixed["gains.hpp"] = snapshot(layout.work).at("gains.hpp");
    REQUIRE(mixed["gains.hpp"] != a.at("gains.hpp"));
    const fs::path dir = fs::path(PIDE_KILL_SETS_DIR) / "mixed_header_new_c_interface_earlier";
    restore(dir, mixed);
}
