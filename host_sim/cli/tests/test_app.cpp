#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pide/cli/app.hpp"
#include "pide/cli/run_outputs.hpp"
#include "xml_check.hpp"

using namespace pide::cli;
using pide::plot::test::xml_problem;

namespace {

const std::filesystem::path configs = PIDE_CLI_TEST_CONFIGS;

struct Outcome {
    int code;
    std::string out, err;
};

Outcome app(std::vector<std::string> args) {
    std::vector<std::string_view> views(args.begin(), args.end());
    std::ostringstream out, err;
    const int code = run_app(views, out, err);
    return {code, out.str(), err.str()};
}

std::filesystem::path fresh_dir(const std::string& name) {
    const auto dir = std::filesystem::path(PIDE_CLI_TEST_SCRATCH) / name;
    std::filesystem::remove_all(dir);
    return dir;
}

std::string read(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST_CASE("help exits 0, usage errors exit 2 with the option named") {
    const Outcome help = app({"--help"});
    CHECK(help.code == exit_ok);
    CHECK(help.out.find("usage:") != std::string::npos);
    const Outcome none = app({});
    CHECK(none.code == exit_usage);
    const Outcome bad = app({"--config", "x.conf", "--scenario", "open", "--out", "o", "--d1-true", "zero"});
    CHECK(bad.code == exit_usage);
    CHECK(bad.err.find("host_sim: option --d1-true: value 'zero'") != std::string::npos);
}

TEST_CASE("configuration errors exit 2 with file, line, key and value") {
    const Outcome bad = app({"--config", (configs / "bad_number.conf").string(), "--scenario", "open", "--out",
                             fresh_dir("bad").string()});
    CHECK(bad.code == exit_usage);
    CHECK(bad.err.find("bad_number.conf:3") != std::string::npos);
    CHECK(bad.err.find("D1") != std::string::npos);
    CHECK(bad.err.find("1x") != std::string::npos);
    CHECK(!std::filesystem::exists(fresh_dir("bad")));
    const Outcome missing = app({"--verify", "--config", (configs / "no_such.conf").string()});
    CHECK(missing.code == exit_usage);
    CHECK(missing.err.find("no_such.conf") != std::string::npos);
}

TEST_CASE("a single compensated run writes every file; the loop settles after t_F") {
    const auto dir = fresh_dir("run");
    const Outcome run = app({"--config", (configs / "quick_case_i.conf").string(), "--scenario", "compensated",
                             "--t-end", "6", "--out", dir.string()});
    INFO(run.err);
    REQUIRE(run.code == exit_ok);
    for (const std::string& name : run_output_files()) {
        CAPTURE(name);
        CHECK(std::filesystem::exists(dir / name));
    }
    const std::string trace = read(dir / "trace.csv");
    CHECK(trace.rfind("t,u_norm,U,u_outlet\n", 0) == 0);
    CHECK(lines(trace) == 1 + 301);  // t = 0, 0.02, ..., 6
    const std::string field = read(dir / "field.csv");
    CHECK(field.rfind("t,x,u\n", 0) == 0);
    CHECK(lines(field) == 1 + field_times_for(6.0) * field_points);
    for (const char* svg : {"norm.svg", "input.svg", "field_map.svg", "field_surface.svg"}) {
        CAPTURE(svg);
        CHECK(xml_problem(read(dir / svg)).empty());
    }
    // docs/numerics.md 6: at T = sensor spacing the residual one period after t_F is about 1e-3 of the peak.
    const std::string summary = read(dir / "summary.txt");
    const auto at = summary.find("after_tf_over_peak = ");
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(summary.substr(at + 21)) < 1e-2);
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
    }
}

TEST_CASE("verify accepts the coarse paper case (i) and rejects case (ii) with Simpson weights") {
    const Outcome accept = app({"--verify", "--config", (configs / "quick_case_i.conf").string(), "--t-end", "30"});
    INFO(accept.out);
    CHECK(accept.code == exit_ok);
    CHECK(accept.out.find("growth_per_unit_time = ") != std::string::npos);
    CHECK(accept.out.find("accepted") != std::string::npos);
    const Outcome reject = app({"--verify", "--config", (configs / "case_ii_simpson.conf").string()});
    INFO(reject.out);
    CHECK(reject.code == exit_rejected);
    CHECK(reject.out.find("rejected") != std::string::npos);
}

TEST_CASE("paper mode writes every run folder and a well-formed index") {
    const auto dir = fresh_dir("paper");
    const Outcome paper = app({"--paper", "--configs", PIDE_CLI_TEST_PAPER_CONFIGS, "--out", dir.string()});
    INFO(paper.err);
    REQUIRE(paper.code == exit_ok);
    const std::string html = read(dir / "index.html");
    CHECK(xml_problem(html).empty());
    for (const char* folder : {"case_i_open", "case_ii_open", "case_i_nominal", "case_ii_nominal",
                               "case_i_compensated", "case_ii_compensated", "case_i_delays_underestimated",
                               "case_i_delays_overestimated"}) {
        CAPTURE(folder);
        CHECK(std::filesystem::exists(dir / folder / "trace.csv"));
        CHECK(std::filesystem::exists(dir / folder / "field_surface.svg"));
        CHECK(html.find(std::string(folder) + "/norm.svg") != std::string::npos);
    }
    for (const char* svg : {"open_vs_nominal.svg", "compensated_norms.svg", "compensated_inputs.svg", "mismatch_norms.svg"}) {
        CAPTURE(svg);
        CHECK(xml_problem(read(dir / svg)).empty());
    }
    // The mismatched runs were simulated with the shifted delays.
    CHECK(html.find("plant D1 = 1.1, D2 = 2.1") != std::string::npos);
    CHECK(html.find("plant D1 = 0.9, D2 = 1.9") != std::string::npos);
}

TEST_CASE("sweep writes the csv and the heatmap") {
    const auto dir = fresh_dir("sweep");
    const Outcome sweep = app({"--sweep", "--config", (configs / "quick_case_i.conf").string(), "--out", dir.string(),
                               "--d1-offsets", "0:0.1:2", "--d2-offsets", "0:0:1", "--t-end", "20"});
    INFO(sweep.err);
    REQUIRE(sweep.code == exit_ok);
    const std::string csv = read(dir / "sweep.csv");
    CHECK(csv.rfind("period,d1_offset,d2_offset,growth_per_unit_time,accepted\n", 0) == 0);
    CHECK(lines(csv) == 3);
    CHECK(xml_problem(read(dir / "sweep.svg")).empty());
}

TEST_CASE("initial data from expressions: zero data stays zero, the default expression is the default") {
    const std::string config = (configs / "quick_case_i.conf").string();
    const auto zero = fresh_dir("zero_data");
    const Outcome run = app({"--config", config, "--scenario", "compensated", "--t-end", "2", "--u0", "0", "--v0", "0",
                             "--p0", "0", "--out", zero.string()});
    INFO(run.err);
    REQUIRE(run.code == exit_ok);
    std::istringstream trace(read(zero / "trace.csv"));
    std::string row;
    std::getline(trace, row);
    std::size_t rows = 0;
    while (std::getline(trace, row)) {
        CAPTURE(row);
        CHECK(row.substr(row.find(',')) == ",0,0,0");
        ++rows;
    }
    CHECK(rows == 101);  // t = 0, 0.02, ..., 2
    const auto standard = fresh_dir("default_data");
    const auto given = fresh_dir("given_u0");
    REQUIRE(app({"--config", config, "--scenario", "open", "--t-end", "2", "--out", standard.string()}).code == exit_ok);
    REQUIRE(app({"--config", config, "--scenario", "open", "--t-end", "2", "--u0", "sin(2*pi*x)", "--out",
                 given.string()})
                .code == exit_ok);
    CHECK(read(given / "trace.csv") == read(standard / "trace.csv"));
    CHECK(read(given / "field.csv") == read(standard / "field.csv"));
    const Outcome bad = app({"--config", config, "--scenario", "open", "--u0", "sin(2*pi*x", "--out",
                             fresh_dir("bad_u0").string()});
    CHECK(bad.code == exit_usage);
    CHECK(bad.err.find("option --u0: value 'sin(2*pi*x': column") != std::string::npos);
}

TEST_CASE("a generation that cannot reach its tolerance exits 3 with the solver's message") {
    const Outcome failed = app({"--config", (configs / "unreachable_tolerance.conf").string(), "--scenario",
                                "compensated", "--t-end", "1", "--out", fresh_dir("unreachable").string()});
    CHECK(failed.code == exit_rejected);
    CHECK(failed.err.find("cannot reach relative error 1e-12 within max_grid = 40") != std::string::npos);
}
