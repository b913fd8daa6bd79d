#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "pide/host_sim/fault_spec.hpp"
#include "pide/host_sim/options.hpp"

using namespace pide::host_sim;

namespace {

Options parse(std::vector<std::string_view> args) { return parse_options(args); }

std::string error_of(std::vector<std::string_view> args) {
    try {
        parse_options(args);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(no error)";
}

bool contains(const std::string& text, std::string_view part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("a single run with every option") {
    const Options o =
        parse({"--config", "a.conf", "--scenario", "nominal", "--out", "dir", "--t-end=7.5", "--d1-true", "1.1",
               "--d2-true", "1.9", "--plant-grid", "800", "--u0", "1 - x", "--v0", "s^2", "--p0=2*s"});
    CHECK(o.mode == Mode::run);
    CHECK(o.config == "a.conf");
    CHECK(o.out == "dir");
    CHECK(o.scenario == pide::sim::Scenario::nominal);
    CHECK(*o.t_end_s == 7.5);
    CHECK(*o.d1_true_s == 1.1);
    CHECK(*o.d2_true_s == 1.9);
    CHECK(*o.plant_grid == 800);
    CHECK(!o.seed);
    REQUIRE(o.u0);
    REQUIRE(o.v0);
    REQUIRE(o.p0);
    CHECK(o.u0->expression(0.25) == 0.75);
    CHECK(o.v0->expression(0.5) == 0.25);
    CHECK(o.v0->text == "s^2");
    CHECK(o.p0->expression(0.5) == 1.0);
    CHECK(*parse({"--verify", "--config", "a.conf", "--seed", "42"}).seed == 42);
}

TEST_CASE("paper, verify, sweep and help modes") {
    const Options paper = parse({"--paper", "--out", "p"});
    CHECK(paper.mode == Mode::paper);
    CHECK(!paper.configs_dir);
    CHECK(*parse({"--paper", "--out", "p", "--configs", "cfg"}).configs_dir == "cfg");
    const Options verify = parse({"--verify", "--config", "a.conf", "--t-end", "40"});
    CHECK(verify.mode == Mode::verify);
    CHECK(*verify.t_end_s == 40.0);
    const Options sweep = parse({"--sweep", "--config", "a.conf", "--out", "s", "--d1-offsets", "-0.2:0.2:5",
                                 "--d2-offsets=0:0:1", "--periods", "0.01,0.005"});
    CHECK(sweep.mode == Mode::sweep);
    REQUIRE(sweep.d1_offsets_s.size() == 5);
    CHECK(sweep.d1_offsets_s[1] == doctest::Approx(-0.1));
    CHECK(sweep.d2_offsets_s == std::vector<double>{0.0});
    CHECK(sweep.periods_s == std::vector<double>{0.01, 0.005});
    CHECK(parse({"--help"}).mode == Mode::help);
    CHECK(parse({"-h", "--out", "ignored"}).mode == Mode::help);
}

TEST_CASE("errors name the option and the value") {
    CHECK(contains(error_of({}), "no options"));
    CHECK(contains(error_of({"--bogus"}), "unknown option '--bogus'"));
    CHECK(contains(error_of({"--bogus"}), "unknown option '--bogus' (see host_sim --help)"));
    CHECK(contains(error_of({"--verfy"}), "unknown option '--verfy' (did you mean '--verify'?)"));
    CHECK(contains(error_of({"--t-ned=3"}), "unknown option '--t-ned=3' (did you mean '--t-end'?)"));
    CHECK(contains(error_of({"--config"}), "option --config: missing value"));
    const std::string bad_number = error_of({"--config", "a", "--scenario", "open", "--out", "o", "--t-end", "12s"});
    CHECK(contains(bad_number, "--t-end"));
    CHECK(contains(bad_number, "'12s'"));
    CHECK(contains(bad_number, "not a number"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "open", "--out", "o", "--t-end", "-1"}), "must be > 0"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "open", "--out", "o", "--t-end", "inf"}), "finite"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "closed", "--out", "o"}),
                   "option --scenario: value 'closed'"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "open", "--out", "o", "--plant-grid", "1.5"}),
                   "option --plant-grid: value '1.5'"));
    CHECK(contains(error_of({"--verify", "--config", "a", "--seed", "-3"}), "option --seed: value '-3'"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "open", "--out", "o", "--seed", "3"}),
                   "option --seed: a single run uses it for --noise only; give --noise SIGMA too"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "compensated", "--out", "o", "--noise", "-0.5"}),
                   "option --noise: value '-0.5': the standard deviation must be >= 0 and at most 1000"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "compensated", "--out", "o", "--noise", "1e4"}),
                   "option --noise: value '1e4': the standard deviation must be >= 0 and at most 1000"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "compensated", "--out", "o", "--noise", "nan"}),
                   "option --noise: value 'nan'"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "nominal", "--out", "o", "--noise", "0.1"}),
                   "option --noise: needs --scenario compensated"));
    CHECK(contains(error_of({"--paper", "--out", "o", "--noise", "0.1"}), "option --noise: not used by --paper"));
    const Options noisy = parse_options(std::vector<std::string_view>{"--config", "a", "--scenario", "compensated",
                                                                      "--out", "o", "--noise=0.002", "--seed", "9"});
    CHECK(noisy.noise_sigma == 0.002);
    CHECK(noisy.seed == 9u);
    CHECK(contains(error_of({"--config", "a", "--scenario", "open", "--out", "o", "--u0", "sin(2*pi*q)"}),
                   "option --u0: value 'sin(2*pi*q)': column 10"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "open", "--out", "o", "--v0", "0.02*sin(pi*x)"}),
                   "option --v0: value '0.02*sin(pi*x)': column 13"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "open", "--out", "o", "--p0", "cos(1.5e0*pi*s"}),
                   "option --p0: value 'cos(1.5e0*pi*s'"));
    CHECK(contains(error_of({"--verify", "--config", "a", "--u0", "0"}), "option --u0: not used by --verify"));
    CHECK(contains(error_of({"--config", "a", "--config", "b"}), "given more than once"));
    CHECK(contains(error_of({"--paper", "--verify"}), "cannot be combined"));
    CHECK(
        contains(error_of({"--paper", "--out", "o", "--scenario", "open"}), "option --scenario: not used by --paper"));
    CHECK(contains(error_of({"--verify", "--config", "a", "--out", "o"}), "option --out: not used by --verify"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "open", "--out", "o", "--periods", "0.1"}),
                   "option --periods: not used"));
    CHECK(contains(error_of({"--config", "a", "--out", "o"}), "needs option --scenario"));
    CHECK(contains(error_of({"--config", "a", "--scenario", "open"}), "needs option --out"));
    CHECK(contains(error_of({"--paper"}), "--paper needs option --out"));
    CHECK(contains(error_of({"--sweep", "--config", "a"}), "--sweep needs option --out"));
    CHECK(contains(error_of({"--verify"}), "--verify needs option --config"));
    CHECK(contains(error_of({"--paper=yes", "--out", "o"}), "takes no value"));
    CHECK(contains(error_of({"--config=", "--scenario", "open", "--out", "o"}), "must not be empty"));
}

TEST_CASE("numeric options are range-checked where they are parsed") {
    const auto run = [](std::string_view option, std::string_view value) {
        return error_of({"--config", "a", "--scenario", "open", "--out", "o", option, value});
    };
    CHECK(contains(run("--t-end", "1e17"), "option --t-end: value '1e17': must be > 0 and at most 1e5"));
    CHECK(contains(run("--d2-true", "1e300"), "option --d2-true: value '1e300': must be > 0 and at most 1e4"));
    CHECK(contains(run("--d1-true", "1e300"), "option --d1-true: value '1e300'"));
    CHECK(contains(run("--d2-true", "1e-9"), "option --d2-true: value '1e-9': must be at least 1/16000"));
    CHECK(contains(run("--plant-grid", "100001"), "option --plant-grid: value '100001': must be between 2 and 16000"));
    CHECK(contains(run("--plant-grid", "1"), "option --plant-grid: value '1'"));
    CHECK(*parse({"--config", "a", "--scenario", "open", "--out", "o", "--d1-true", "1e-12"}).d1_true_s == 1e-12);
    CHECK(*parse({"--config", "a", "--scenario", "open", "--out", "o", "--t-end", "1e5"}).t_end_s == 1e5);
}

TEST_CASE("ranges and lists") {
    const std::vector<double> r = parse_range("--d1-offsets", "-0.3:0.3:7");
    REQUIRE(r.size() == 7);
    for (std::size_t k = 0; k < r.size(); ++k) CHECK(r[k] == doctest::Approx(-0.3 + 0.1 * static_cast<double>(k)));
    CHECK(parse_range("--x", "0.5:0.5:1") == std::vector<double>{0.5});
    CHECK(parse_range("--x", "1:0:3") == std::vector<double>{1.0, 0.5, 0.0});
    for (const char* bad : {"0:1", "0:1:2:3", "a:1:2", "0:1:0", "0:1:1", "0:1:x", "0:1:-2", "0:1:5000"}) {
        CAPTURE(bad);
        CHECK_THROWS_AS(parse_range("--d2-offsets", bad), UsageError);
    }
    try {
        parse_range("--d2-offsets", "0:1");
    } catch (const UsageError& e) {
        CHECK(contains(e.what(), "option --d2-offsets: value '0:1': expected first:last:count"));
    }
    CHECK(parse_positive_list("--periods", "0.01") == std::vector<double>{0.01});
    CHECK(parse_positive_list("--periods", "0.02,0.01,5e-3") == std::vector<double>{0.02, 0.01, 0.005});
    for (const char* bad : {"", "0.01,", ",0.01", "0.01,,0.02", "0", "-0.01", "abc"}) {
        CAPTURE(bad);
        CHECK_THROWS_AS(parse_positive_list("--periods", bad), UsageError);
    }
}

TEST_CASE("usage text mentions every option") {
    const std::string usage = usage_text();
    for (const char* option :
         {"--config",  "--scenario", "--out",     "--t-end",  "--d1-true", "--d2-true",    "--plant-grid",
          "--seed",    "--paper",    "--configs", "--verify", "--sweep",   "--d1-offsets", "--d2-offsets",
          "--periods", "--help",     "--u0",      "--v0",     "--p0",      "--faults"}) {
        CAPTURE(option);
        CHECK(contains(usage, option));
    }
}

TEST_CASE("expressions in s name s, not x, in their errors") {
    const auto run = [](std::string_view option, std::string_view value) {
        return error_of({"--config", "a", "--scenario", "open", "--out", "o", option, value});
    };
    for (const char* option : {"--v0", "--p0"}) {
        CAPTURE(option);
        const std::string unknown = run(option, "y*s");
        CHECK(contains(unknown, "value 'y*s': column 1: unknown variable 'y' (allowed: s, pi, e)"));
        CHECK_FALSE(contains(unknown, "allowed: x"));
        const std::string call = run(option, "1 + s(2)");
        CHECK(contains(call, "column 5: unknown function 's'"));
        CHECK(contains(run(option, "x*s"), "unknown variable 'x' (allowed: s, pi, e)"));
    }
    CHECK(contains(run("--u0", "y*x"), "unknown variable 'y' (allowed: x, pi, e)"));
}

TEST_CASE("echoed values are cut to about 80 characters") {
    CHECK(echoed("short") == "short");
    const std::string exact(80, 'a');
    CHECK(echoed(exact) == exact);
    const std::string long_text = std::string(100, 'a') + "TAIL";
    const std::string cut = echoed(long_text);
    CHECK(cut.size() <= 80);
    CHECK(contains(cut, "..."));
    CHECK(cut.rfind("aaaa", 0) == 0);
    CHECK(cut.ends_with("TAIL"));
    // A multi-byte UTF-8 character is never split.
    std::string accents;
    for (int k = 0; k < 60; ++k) accents += "\xc3\xa9";  // U+00E9, two bytes
    const std::string cut_accents = echoed(accents);
    CHECK(cut_accents.size() <= 80);
    for (std::size_t i = 0; i + 1 < cut_accents.size(); ++i)
        if (static_cast<unsigned char>(cut_accents[i]) == 0xc3)
            CHECK(static_cast<unsigned char>(cut_accents[i + 1]) == 0xa9);
    CHECK(static_cast<unsigned char>(cut_accents.back()) != 0xc3);
    const std::string huge(5000, '7');
    for (const std::string& message :
         {error_of({"--config", "a", "--scenario", "open", "--out", "o", "--t-end", huge}),
          error_of({"--config", "a", "--scenario", "open", "--out", "o", "--u0", "1 + " + huge + "q"}),
          error_of({"--config", "a", "--scenario", huge, "--out", "o"}), error_of({"--" + huge}),
          error_of({"--paper=" + huge, "--out", "o"})}) {
        CAPTURE(message);
        CHECK(message.size() < 250);
        CHECK(contains(message, "..."));
    }
}

namespace {

std::string fault_error(std::string_view spec) {
    try {
        parse_fault_spec(spec);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string resolve_error(std::string_view spec, double t_end_s = 30.0) {
    try {
        resolve_faults(parse_fault_spec(spec), 0.01, 101, t_end_s);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("--faults: the four kinds, sensor lists and the outlet") {
    const FaultSpec spec = parse_fault_spec(
        "nan:sensors=0-9+20,t=5,steps=50; spike:sensor=outlet,t=8,value=1e3;stuck:sensor=3,t=4;"
        "dropout:t=6,duration=0.2;stuck:sensors=4,t=1,value=-2,duration=0.05;");
    REQUIRE(spec.items.size() == 5);
    CHECK(spec.items[0].kind == FaultItemKind::nan);
    CHECK(spec.items[1].text == "spike:sensor=outlet,t=8,value=1e3");
    const std::vector<pide::sim::SampleFault> faults = resolve_faults(spec, 0.01, 101, 30.0);
    REQUIRE(faults.size() == 5);
    std::vector<std::size_t> burst{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 20};
    CHECK(faults[0].sensors == burst);
    CHECK(faults[0].steps == 50);
    CHECK(faults[0].t_s == 5.0);
    CHECK(faults[1].kind == pide::sim::SampleFaultKind::spike);
    CHECK(faults[1].sensors == std::vector<std::size_t>{100});
    CHECK(faults[1].steps == 1);
    CHECK(faults[1].value == 1e3);
    CHECK(faults[2].kind == pide::sim::SampleFaultKind::stuck);
    CHECK(faults[2].steps == pide::sim::SampleFault::kUntilTheEnd);
    CHECK(std::isnan(faults[2].value));
    CHECK(faults[3].kind == pide::sim::SampleFaultKind::nan);
    CHECK(faults[3].sensors == std::vector<std::size_t>{100});
    CHECK(faults[3].steps == 20);
    CHECK(faults[4].steps == 5);
    CHECK(faults[4].value == -2.0);
    const Options o =
        parse({"--config", "a", "--scenario", "compensated", "--out", "o", "--faults", "dropout:t=1,duration=1"});
    REQUIRE(o.faults);
    CHECK(o.faults->text == "dropout:t=1,duration=1");
}

TEST_CASE("--faults: errors name the item and what is wrong with it") {
    CHECK(contains(fault_error(""), "option --faults: value '': no fault given"));
    CHECK(contains(fault_error("nan:sensors=1,t=1,steps=2;;spike:sensor=1,t=1,value=1"), "item 2 is empty"));
    CHECK(contains(fault_error("drop:t=1"),
                   "item 1 'drop:t=1': unknown kind 'drop' (expected nan, stuck, dropout or spike)"));
    CHECK(contains(fault_error("nan"), "item 1 'nan': nan needs sensors, t and steps"));
    CHECK(contains(fault_error("spike:sensor=outlet,t=8"), "item 1 'spike:sensor=outlet,t=8': spike needs value"));
    CHECK(contains(fault_error("nan:sensors=1,t=1,steps=2;spike:sensor=1,t=2,valu=3"),
                   "item 2 'spike:sensor=1,t=2,valu=3': spike takes sensors, t and value, not 'valu'"));
    CHECK(contains(fault_error("stuck:sensor=1,t=2,steps=3"),
                   "stuck takes sensors, t, and optionally value or duration, not 'steps'"));
    CHECK(contains(fault_error("nan:sensors=1,t=1,t=2,steps=1"), "key 't' given twice"));
    CHECK(contains(fault_error("nan:sensors=1,sensor=2,t=1,steps=1"), "key 'sensors' given twice"));
    CHECK(contains(fault_error("nan:sensors=1,t=soon,steps=1"), "t = 'soon': not a finite number"));
    CHECK(contains(fault_error("nan:sensors=1,t=-1,steps=1"), "t = -1: must be >= 0"));
    CHECK(contains(fault_error("nan:sensors=1,t=1,steps=0"), "steps = 0: must be 1 to 1e9"));
    CHECK(contains(fault_error("nan:sensors=1,t=1,steps=1.5"), "steps = '1.5': not a non-negative integer"));
    CHECK(contains(fault_error("dropout:t=1,duration=0"), "duration = 0: must be > 0"));
    CHECK(contains(fault_error("nan:sensors=9-3,t=1,steps=1"), "range '9-3' runs backwards"));
    CHECK(contains(fault_error("nan:sensors=1+,t=1,steps=1"), "expected indices, A-B ranges or outlet joined by +"));
    CHECK(contains(fault_error("nan:sensors=inlet,t=1,steps=1"), "sensors = 'inlet': not a non-negative integer"));
    CHECK(contains(fault_error("nan:sensors=1,t=1,steps=1;t=1"), "item 2 't=1': unknown kind 't=1'"));
    CHECK(contains(fault_error("nan:sensors=1,t"), "'t' is not key=value"));
    CHECK(contains(
        resolve_error("nan:sensors=0-200,t=1,steps=1"),
        "item 1 'nan:sensors=0-200,t=1,steps=1': sensor 200 is not one of the 101 sensors (0 to 100, 100 = outlet)"));
    CHECK(contains(resolve_error("spike:sensor=outlet,t=40,value=1"),
                   "t = 40 is after the last sample instant of the run (t_end = 30)"));
    CHECK(contains(resolve_error("dropout:t=1.001,duration=0.005"),
                   "duration = 0.005 covers no sample instant (period 0.01)"));
    CHECK(contains(
        error_of({"--config", "a", "--scenario", "nominal", "--out", "o", "--faults", "dropout:t=1,duration=1"}),
        "option --faults: needs --scenario compensated"));
    CHECK(contains(error_of({"--verify", "--config", "a", "--faults", "dropout:t=1,duration=1"}),
                   "option --faults: not used by --verify"));
    const std::string long_item = "nan:sensors=1,t=1,steps=1,comment=" + std::string(300, 'x');
    const std::string cut = fault_error(long_item);
    CHECK(cut.size() < 250);
    CHECK(contains(cut, "..."));
}

TEST_CASE("each mode refuses exactly the options its --help synopsis does not name") {
    // The synopses as --help prints them: a line starting "  host_sim " and its
    // continuation lines starting with '['.
    const std::string usage = usage_text();
    std::vector<std::string> synopses;
    std::size_t begin = 0;
    while (begin < usage.size()) {
        const std::size_t end = std::min(usage.find('\n', begin), usage.size());
        const std::string line = usage.substr(begin, end - begin);
        const std::size_t text = line.find_first_not_of(' ');
        if (line.rfind("  host_sim ", 0) == 0)
            synopses.push_back(line);
        else if (!synopses.empty() && text != std::string::npos && line[text] == '[' && text > 2)
            synopses.back().append(" ").append(line, text);
        begin = end + 1;
    }
    const auto synopsis_of = [&](std::string_view mode_flag) {
        for (const std::string& s : synopses) {
            const bool single_run = mode_flag.empty() && contains(s, "--scenario");
            if (single_run ||
                (!mode_flag.empty() && s.rfind(std::string("  host_sim ").append(mode_flag).append(" "), 0) == 0))
                return s;
        }
        FAIL("no synopsis for mode '" << mode_flag << "'");
        return std::string();
    };
    const std::vector<std::string_view> valued{
        "--config",  "--scenario", "--out",     "--configs", "--pil-images", "--d1-offsets", "--d2-offsets",
        "--periods", "--t-end",    "--d1-true", "--d2-true", "--plant-grid", "--u0",         "--v0",
        "--p0",      "--faults",   "--noise",   "--seed",    "--pil",        "--cpu-hz",     "--pil-timeout"};
    for (std::string_view mode : {"", "--paper", "--verify", "--sweep", "--repair"}) {
        const std::string synopsis = synopsis_of(mode);
        for (std::string_view option : valued) {
            CAPTURE(mode);
            CAPTURE(option);
            const bool named = contains(synopsis, std::string(option).append(" "));
            std::vector<std::string_view> args;
            if (!mode.empty()) args.push_back(mode);
            args.push_back(option);
            args.push_back("1");
            const std::string error = error_of(args);
            CHECK(contains(error, std::string("option ").append(option).append(": not used by")) == !named);
        }
    }
}
