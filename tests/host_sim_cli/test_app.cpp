#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "pide/host_sim/app.hpp"
#include "pide/host_sim/run_outputs.hpp"
#include "xml_check.hpp"

using namespace pide::host_sim;
using pide::plot::test::elements_with_text;
using pide::plot::test::find_elements;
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

/// A fresh folder outside the source tree (and outside an in-tree build folder), as an
/// out-of-tree build has it: links from it into the source tree climb out with "../".
struct OutsideDir {
    std::filesystem::path path;
    explicit OutsideDir(const std::string& name)
        : path(std::filesystem::temp_directory_path() / ("pide_cli_" + name + "_" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(path);
    }
    ~OutsideDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};

/// Whether text prints the absolute path anywhere but as the tail of a relative link
/// ("../../<path>" climbs to the root and down again: it holds the path as a substring).
bool prints_absolute(const std::string& text, const std::string& path) {
    for (std::size_t at = text.find(path); at != std::string::npos; at = text.find(path, at + 1))
        if (at < 2 || text.compare(at - 2, 2, "..") != 0) return true;
    return false;
}

std::string read(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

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
    const Outcome bad = app(
        {"--config", (configs / "bad_number.conf").string(), "--scenario", "open", "--out", fresh_dir("bad").string()});
    CHECK(bad.code == exit_usage);
    CHECK(bad.err.find("bad_number.conf:3") != std::string::npos);
    CHECK(bad.err.find("D1") != std::string::npos);
    CHECK(bad.err.find("1x") != std::string::npos);
    CHECK(!std::filesystem::exists(fresh_dir("bad")));
    const Outcome missing = app({"--verify", "--config", (configs / "no_such.conf").string()});
    CHECK(missing.code == exit_usage);
    CHECK(missing.err.find("no_such.conf") != std::string::npos);
}

TEST_CASE("a single compensated run writes every file, and the loop settles after t_F") {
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
    CHECK(trace.rfind("t,u_norm,U,u_outlet,status,bad_samples\n", 0) == 0);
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
    // summary.json carries every numeric key of summary.txt with the same value.
    const std::string json = read(dir / "summary.json");
    CHECK(json.front() == '{');
    std::istringstream summary_lines(summary);
    std::size_t compared = 0;
    for (std::string line; std::getline(summary_lines, line);) {
        const auto eq = line.find(" = ");
        if (line.empty() || line[0] == '#' || eq == std::string::npos) continue;
        const std::string key = line.substr(0, eq);
        const std::string value = line.substr(eq + 3);
        const auto in_json = json.find("\"" + key + "\": ");
        CAPTURE(key);
        REQUIRE(in_json != std::string::npos);
        const std::string json_value = json.substr(in_json + key.size() + 4);
        if (key == "plant_period_on_grid") {
            CHECK(json_value.rfind(value[0] == '1' ? "true" : "false", 0) == 0);
        } else if (value == "nan") {
            CHECK(json_value.rfind("null", 0) == 0);
        } else {
            CHECK(std::stod(json_value) == doctest::Approx(std::stod(value)).epsilon(1e-5));
        }
        ++compared;
    }
    CHECK(compared >= 18);
    // field_matrix.csv: the long field.csv as a matrix, x across and t down.
    std::istringstream long_rows(field);
    std::istringstream matrix_rows(read(dir / "field_matrix.csv"));
    std::string header;
    std::getline(long_rows, header);
    std::getline(matrix_rows, header);
    std::vector<double> xs;
    {
        std::istringstream cells(header);
        std::string cell;
        std::getline(cells, cell, ',');
        CHECK(cell == "t");
        while (std::getline(cells, cell, ',')) xs.push_back(std::stod(cell));
    }
    CHECK(xs.size() == field_points);
    std::size_t rows = 0;
    for (std::string row; std::getline(matrix_rows, row); ++rows) {
        std::istringstream cells(row);
        std::string t;
        std::getline(cells, t, ',');
        for (std::size_t q = 0; q < xs.size(); ++q) {
            std::string u, long_row;
            std::getline(cells, u, ',');
            std::getline(long_rows, long_row);
            std::istringstream long_cells(long_row);
            std::string long_t, long_x, long_u;
            std::getline(long_cells, long_t, ',');
            std::getline(long_cells, long_x, ',');
            std::getline(long_cells, long_u, ',');
            CHECK(long_t == t);
            CHECK(std::stod(long_x) == xs[q]);
            CHECK(long_u == u);
        }
    }
    CHECK(rows == field_times_for(6.0));
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
    }
}

TEST_CASE("settings a run cannot use exit 2 with the option and value named") {
    const std::string config = (configs / "quick_case_i.conf").string();
    const auto out = fresh_dir("refused").string();
    const Outcome short_run = app({"--config", config, "--scenario", "open", "--out", out, "--t-end", "0.001"});
    CHECK(short_run.code == exit_usage);
    CHECK(short_run.err.find("option --t-end: value '0.001': a run needs at least 0.1") != std::string::npos);
    const Outcome grid = app({"--config", config, "--scenario", "open", "--out", out, "--plant-grid", "1001"});
    CHECK(grid.code == exit_usage);
    CHECK(grid.err.find("--plant-grid 1001") != std::string::npos);
    CHECK(grid.err.find("usable grids: 50, 100, 150, 200, ... 16000 (every 50), default 400") != std::string::npos);
    const Outcome u0 = app({"--config", config, "--scenario", "open", "--out", out, "--u0", "1/(x - 0.5)"});
    CHECK(u0.code == exit_usage);
    CHECK(u0.err.find("option --u0: value '1/(x - 0.5)': not finite at x = 0.5") != std::string::npos);
    const Outcome p0 = app({"--config", config, "--scenario", "open", "--out", out, "--p0", "log(s)"});
    CHECK(p0.code == exit_usage);
    CHECK(p0.err.find("option --p0: value 'log(s)': not finite at s = 0") != std::string::npos);
    const Outcome horizon = app({"--verify", "--config", config, "--t-end", "10.01"});
    CHECK(horizon.code == exit_usage);
    CHECK(horizon.err.find("option --t-end: value '10.01': below the verification's minimum horizon 40") !=
          std::string::npos);
    const Outcome sweep = app({"--sweep", "--config", config, "--out", out, "--t-end", "12"});
    CHECK(sweep.code == exit_usage);
    CHECK(sweep.err.find("option --t-end: value '12'") != std::string::npos);
    const Outcome periods = app({"--sweep", "--config", config, "--out", out, "--periods", "1e-5"});
    CHECK(periods.code == exit_usage);
    CHECK(periods.err.find("option --periods: value '1e-5': the gain tables at this period would take") !=
          std::string::npos);
}

TEST_CASE("a configuration over its table budget or with huge delays exits 2, before any memory is spent") {
    const auto dir = fresh_dir("budget");
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "tiny_period.conf") << "c = sin(pi*x)\nf = exp(x+y^2)\nD1 = 1\nD2 = 2\nperiod = 1e-6\n"
                                               "sensors = 101\n";
    std::ofstream(dir / "huge_delay.conf") << "c = sin(pi*x)\nf = exp(x+y^2)\nD1 = 1e300\nD2 = 2\nperiod = 0.01\n"
                                              "sensors = 101\n";
    const auto out = (dir / "out").string();
    const Outcome tiny =
        app({"--config", (dir / "tiny_period.conf").string(), "--scenario", "compensated", "--out", out});
    CHECK(tiny.code == exit_usage);
    CHECK(tiny.err.find("tiny_period.conf:5: key 'period'") != std::string::npos);
    CHECK(tiny.err.find("max_table_bytes") != std::string::npos);
    // Every scenario checks the budget first, as --verify does, whatever the run would refuse later.
    std::ofstream(dir / "tiniest_period.conf") << "c = sin(pi*x)\nf = exp(x+y^2)\nD1 = 1\nD2 = 2\nperiod = 1e-300\n"
                                                  "sensors = 11\n";
    for (const char* scenario : {"open", "nominal", "compensated"}) {
        for (const char* name : {"tiny_period.conf", "tiniest_period.conf"}) {
            CAPTURE(scenario);
            CAPTURE(name);
            const Outcome over = app({"--config", (dir / name).string(), "--scenario", scenario, "--out", out});
            CHECK(over.code == exit_usage);
            CHECK(over.err.find(std::string(name) + ":5: key 'period'") != std::string::npos);
            CHECK(over.err.find("max_table_bytes") != std::string::npos);
            CHECK(over.err.find("t_end") == std::string::npos);
        }
    }
    // Within a raised budget the open loop still needs a plant grid finer than the finest.
    std::ofstream(dir / "tiny_period_big_budget.conf") << "c = sin(pi*x)\nf = exp(x+y^2)\nD1 = 1\nD2 = 2\n"
                                                          "period = 1e-6\nsensors = 101\n"
                                                          "max_table_bytes = 1099511627776\n";
    const Outcome tiny_open =
        app({"--config", (dir / "tiny_period_big_budget.conf").string(), "--scenario", "open", "--out", out});
    CHECK(tiny_open.code == exit_usage);
    CHECK(tiny_open.err.find("above the largest, 16000") != std::string::npos);
    const Outcome tiny_verify = app({"--verify", "--config", (dir / "tiny_period.conf").string()});
    CHECK(tiny_verify.code == exit_usage);
    const Outcome huge = app({"--config", (dir / "huge_delay.conf").string(), "--scenario", "open", "--out", out});
    CHECK(huge.code == exit_usage);
    CHECK(huge.err.find("max_table_bytes") != std::string::npos);
    std::ofstream(dir / "long_delay_big_budget.conf") << "c = sin(pi*x)\nf = exp(x+y^2)\nD1 = 2e4\nD2 = 2\n"
                                                         "period = 0.01\nsensors = 11\n"
                                                         "max_table_bytes = 1099511627776\n";
    const Outcome long_delay =
        app({"--config", (dir / "long_delay_big_budget.conf").string(), "--scenario", "open", "--out", out});
    CHECK(long_delay.code == exit_usage);
    CHECK(long_delay.err.find("d1_true = 20000") != std::string::npos);
    const Outcome huge_verify = app({"--verify", "--config", (dir / "huge_delay.conf").string()});
    CHECK(huge_verify.code == exit_usage);
    CHECK(huge_verify.err.find("max_table_bytes") != std::string::npos);
}

TEST_CASE("verify accepts the coarse paper case (i) and rejects case (ii) with Simpson weights") {
    const Outcome accept = app({"--verify", "--config", (configs / "quick_case_i.conf").string(), "--t-end", "40"});
    INFO(accept.out);
    CHECK(accept.code == exit_ok);
    CHECK(accept.out.find("growth_per_unit_time = ") != std::string::npos);
    CHECK(accept.out.find("window_growth = ") != std::string::npos);
    CHECK(accept.out.find("accepted") != std::string::npos);
    const Outcome reject = app({"--verify", "--config", (configs / "case_ii_simpson.conf").string()});
    INFO(reject.out);
    CHECK(reject.code == exit_rejected);
    CHECK(reject.out.find("rejected") != std::string::npos);
}

TEST_CASE("paper mode writes every run folder, the comparisons, the gains and a well-formed index") {
    const OutsideDir outside("paper");
    const auto& dir = outside.path;
    // What the paper target's gains_gen writes first, in part: the page links what it finds.
    std::filesystem::create_directories(dir / "gains" / "case_i");
    std::ofstream(dir / "gains" / "case_i" / "J1.csv") << "y,value\n";
    std::ofstream(dir / "gains" / "paper_case_ii.hpp") << "// header\n";
    const Outcome paper = app({"--paper", "--configs", PIDE_CLI_TEST_PAPER_CONFIGS, "--out", dir.string()});
    INFO(paper.err);
    REQUIRE(paper.code == exit_ok);
    const std::string html = read(dir / "index.html");
    CHECK(xml_problem(html).empty());
    for (const char* folder : {"case_i_open", "case_ii_open", "case_i_nominal", "case_ii_nominal", "case_i_compensated",
                               "case_ii_compensated", "case_i_delays_underestimated", "case_i_delays_overestimated",
                               "case_i_outlet", "case_ii_outlet", "case_i_outlet_noise"}) {
        CAPTURE(folder);
        CHECK(std::filesystem::exists(dir / folder / "trace.csv"));
        CHECK(std::filesystem::exists(dir / folder / "field_surface.svg"));
        CHECK(html.find(std::string(folder) + "/norm.svg") != std::string::npos);
    }
    for (const char* svg : {"open_vs_nominal.svg", "compensated_norms.svg", "compensated_inputs.svg",
                            "mismatch_norms.svg", "mismatch_inputs.svg", "gains_K_case_i.svg", "gains_K_case_ii.svg",
                            "gains_J_case_i.svg", "gains_J_case_ii.svg", "gains_J1.svg", "gains_G1.svg", "gains_J0.svg",
                            "outlet_norms.svg", "outlet_noise.svg", "outlet_inputs.svg", "state_vs_outlet.svg"}) {
        CAPTURE(svg);
        const std::string text = read(dir / svg);
        CHECK(xml_problem(text).empty());
        CHECK(html.find(std::string("src=\"") + svg + "\"") != std::string::npos);
    }
    // Without PIL images the section "On the target" is there and says it was skipped; nothing ran.
    CHECK(html.find("id=\"target\"") != std::string::npos);
    CHECK(html.find("Skipped: no PIL images were given") != std::string::npos);
    CHECK(!std::filesystem::exists(dir / "case_i_compensated_pil"));
    CHECK(!std::filesystem::exists(dir / "target_norms.svg"));
    // The mismatch runs' inputs: three series, each with its own dash pattern.
    const std::string mismatch_inputs = read(dir / "mismatch_inputs.svg");
    const auto polylines = find_elements(mismatch_inputs, "polyline");
    REQUIRE(polylines.size() == 3);
    CHECK(polylines[0].attribute("stroke-dasharray") != polylines[1].attribute("stroke-dasharray"));
    CHECK(polylines[1].attribute("stroke-dasharray") != polylines[2].attribute("stroke-dasharray"));
    CHECK(elements_with_text(mismatch_inputs, "text", "t [s]").size() == 1);
    // t_F on the compensated runs only.
    CHECK(read(dir / "open_vs_nominal.svg").find("t_F") == std::string::npos);
    CHECK(read(dir / "case_i_open" / "norm.svg").find("t_F") == std::string::npos);
    CHECK(read(dir / "case_i_nominal" / "field_map.svg").find("t_F") == std::string::npos);
    CHECK(read(dir / "case_i_compensated" / "norm.svg").find("t_F = 4") != std::string::npos);
    // The gains section links gains/ and the files found there; the configurations are
    // linked relative to the page and no absolute path is printed.
    std::set<std::string> hrefs;
    for (const auto& a : find_elements(html, "a")) hrefs.insert(a.attribute("href"));
    for (const char* href : {"gains/", "gains/case_i/J1.csv", "gains/paper_case_ii.hpp", "#gains"}) {
        CAPTURE(href);
        CHECK(hrefs.count(href) == 1);
    }
    CHECK(hrefs.count("gains/case_ii/J1.csv") == 0);
    CHECK(find_elements(html, "h2").size() >= 4 + 11);
    // The outlet section: its heading, t = 1 and 1 + t_F on the norms, the observer error in the runs.
    CHECK(elements_with_text(html, "h2", "Outlet sensor only").size() == 1);
    const std::string outlet_norms = read(dir / "outlet_norms.svg");
    CHECK(elements_with_text(outlet_norms, "text", "t = 1").size() == 1);
    CHECK(elements_with_text(outlet_norms, "text", "1 + t_F = 5").size() == 1);
    CHECK(find_elements(outlet_norms, "polyline").size() == 4);
    CHECK(read(dir / "case_i_outlet" / "trace.csv").rfind("t,u_norm,U,u_outlet,status,bad_samples,e_norm\n", 0) == 0);
    CHECK(read(dir / "case_i_compensated" / "trace.csv").find("e_norm") == std::string::npos);
    CHECK(html.find("noise sigma = 0.001 on y") != std::string::npos);
    for (const char* name :
         {"paper_case_i.conf", "paper_case_ii.conf", "paper_case_i_outlet.conf", "paper_case_ii_outlet.conf"}) {
        CAPTURE(name);
        const auto links = elements_with_text(html, "a", name);
        REQUIRE(links.size() == 1);
        const std::string href = links[0].attribute("href");
        CHECK(std::filesystem::path(href).is_relative());
        CHECK(std::filesystem::exists(dir / href));
    }
    CHECK_FALSE(prints_absolute(html, std::filesystem::absolute(PIDE_CLI_TEST_PAPER_CONFIGS).string()));
    CHECK(prints_absolute("see /a/b/c.conf", "/a/b"));  // the check itself
    CHECK_FALSE(prints_absolute("href=\"../../a/b/c.conf\"", "/a/b"));
    // The mismatched runs were simulated with the shifted delays.
    CHECK(html.find("plant D1 = 1.1, D2 = 2.1") != std::string::npos);
    CHECK(html.find("plant D1 = 0.9, D2 = 1.9") != std::string::npos);
}

TEST_CASE("verify and sweep with a saturation verify the linear loop and say so") {
    const Outcome linear = app({"--verify", "--config", (configs / "quick_case_i.conf").string(), "--t-end", "40"});
    const Outcome saturated =
        app({"--verify", "--config", (configs / "quick_case_i_saturated.conf").string(), "--t-end", "40"});
    INFO(saturated.out);
    INFO(saturated.err);
    CHECK(saturated.code == exit_ok);
    CHECK(linear.out.find("saturation") == std::string::npos);
    CHECK(saturated.out.find("saturation = not applied: the verdict is on the linear loop (the configuration's limits "
                             "-0.05, 0.05 removed") != std::string::npos);
    const auto growth = [](const std::string& out) {
        const auto at = out.find("growth_per_unit_time = ");
        return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 23));
    };
    CHECK(growth(saturated.out) == growth(linear.out));
    CHECK(growth(saturated.out) < 0.95);
    const auto dir = fresh_dir("sweep_saturated");
    const Outcome sweep = app({"--sweep", "--config", (configs / "quick_case_i_saturated.conf").string(), "--out",
                               dir.string(), "--d1-offsets", "0:0.1:2", "--d2-offsets", "0:0:1", "--t-end", "40"});
    INFO(sweep.err);
    REQUIRE(sweep.code == exit_ok);
    CHECK(sweep.out.find("saturation = not applied") != std::string::npos);
    CHECK(read(dir / "sweep.svg").find("linear loop (saturation not applied)") != std::string::npos);
}

TEST_CASE("sweep writes the csv and the heatmap") {
    const auto dir = fresh_dir("sweep");
    const Outcome sweep = app({"--sweep", "--config", (configs / "quick_case_i.conf").string(), "--out", dir.string(),
                               "--d1-offsets", "0:0.1:2", "--d2-offsets", "0:0:1", "--t-end", "40"});
    INFO(sweep.err);
    REQUIRE(sweep.code == exit_ok);
    const std::string csv = read(dir / "sweep.csv");
    CHECK(csv.rfind("period,d1_offset,d2_offset,growth_per_unit_time,accepted,conclusive\n", 0) == 0);
    CHECK(lines(csv) == 3);
    CHECK(xml_problem(read(dir / "sweep.svg")).empty());
    // The point at the design delays is what an independent --verify of the same horizon and seed finds.
    std::istringstream rows(csv);
    std::string header, first;
    std::getline(rows, header);
    std::getline(rows, first);
    std::vector<double> fields;
    std::istringstream cells(first);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(std::stod(cell));
    REQUIRE(fields.size() == 6);
    CHECK(fields[1] == 0.0);
    const Outcome verify = app({"--verify", "--config", (configs / "quick_case_i.conf").string(), "--t-end", "40"});
    const auto at = verify.out.find("growth_per_unit_time = ");
    REQUIRE(at != std::string::npos);
    CHECK(fields[3] == doctest::Approx(std::stod(verify.out.substr(at + 23))).epsilon(1e-5));
    CHECK(fields[4] == (verify.code == exit_ok ? 1.0 : 0.0));
    CHECK(fields[5] == 1.0);
}

TEST_CASE("verify accepts a loop that reaches exactly zero") {
    const auto dir = fresh_dir("zero_loop");
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "zero.conf") << "c = 0\nf = 0\nD1 = 1\nD2 = 2\nperiod = 0.01\nsensors = 11\n";
    const Outcome zero = app({"--verify", "--config", (dir / "zero.conf").string()});
    INFO(zero.out);
    INFO(zero.err);
    CHECK(zero.code == exit_ok);
    CHECK(zero.out.find("growth_per_unit_time = 0\n") != std::string::npos);
}

TEST_CASE("a kernel not finite below the diagonal runs: only y >= x is sampled") {
    const auto dir = fresh_dir("sqrt_kernel");
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "sqrt.conf") << "c = sin(pi*x)\nf = sqrt(y - x + 0.5)\nD1 = 1\nD2 = 2\nperiod = 0.02\n"
                                        "sensors = 51\n";
    const Outcome run = app({"--config", (dir / "sqrt.conf").string(), "--scenario", "compensated", "--t-end", "5",
                             "--out", (dir / "out").string()});
    INFO(run.err);
    CHECK(run.code == exit_ok);
    CHECK(run.out.find("plant_grid = 400") != std::string::npos);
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
        CHECK(row.substr(row.find(',')) == ",0,0,0,0,0");
        ++rows;
    }
    CHECK(rows == 101);  // t = 0, 0.02, ..., 2
    const auto standard = fresh_dir("default_data");
    const auto given = fresh_dir("given_u0");
    REQUIRE(app({"--config", config, "--scenario", "open", "--t-end", "2", "--out", standard.string()}).code ==
            exit_ok);
    REQUIRE(
        app({"--config", config, "--scenario", "open", "--t-end", "2", "--u0", "sin(2*pi*x)", "--out", given.string()})
            .code == exit_ok);
    CHECK(read(given / "trace.csv") == read(standard / "trace.csv"));
    CHECK(read(given / "field.csv") == read(standard / "field.csv"));
    const Outcome bad =
        app({"--config", config, "--scenario", "open", "--u0", "sin(2*pi*x", "--out", fresh_dir("bad_u0").string()});
    CHECK(bad.code == exit_usage);
    CHECK(bad.err.find("option --u0: value 'sin(2*pi*x': column") != std::string::npos);
}

TEST_CASE("a generation that cannot reach its tolerance exits 3 with the solver's message") {
    const Outcome failed = app({"--config", (configs / "unreachable_tolerance.conf").string(), "--scenario",
                                "compensated", "--t-end", "1", "--out", fresh_dir("unreachable").string()});
    CHECK(failed.code == exit_rejected);
    CHECK(failed.err.find("cannot reach relative error 1e-12 within max_grid = 40") != std::string::npos);
}

namespace {

/// Every regular file under dir (relative path -> contents).
std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
        if (entry.is_regular_file()) files[std::filesystem::relative(entry.path(), dir).string()] = read(entry.path());
    return files;
}

/// Replaces dir/name by a folder holding one file: no file can be renamed over it.
void block_with_folder(const std::filesystem::path& dir, const std::string& name) {
    std::filesystem::remove(dir / name);
    std::filesystem::create_directories(dir / name);
    std::ofstream(dir / name / "keep.txt") << "not an output\n";
}

}  // namespace

TEST_CASE("a single run whose output cannot be written leaves the earlier run's files, not a mix") {
    const auto dir = fresh_dir("mixed_run");
    const std::string config = (configs / "quick_case_i.conf").string();
    REQUIRE(app({"--config", config, "--scenario", "open", "--t-end", "2", "--out", dir.string()}).code == exit_ok);
    block_with_folder(dir, "norm.svg");
    const auto before = snapshot(dir);
    const Outcome failed =
        app({"--config", config, "--scenario", "compensated", "--t-end", "3", "--out", dir.string()});
    CHECK(failed.code == exit_usage);
    CHECK(failed.err.find("norm.svg") != std::string::npos);
    CHECK(snapshot(dir) == before);
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
    CHECK(entries == run_output_files().size());  // no scratch folder left behind
    // Unblocked, the same run replaces the whole set.
    std::filesystem::remove_all(dir / "norm.svg");
    REQUIRE(app({"--config", config, "--scenario", "compensated", "--t-end", "3", "--out", dir.string()}).code ==
            exit_ok);
    const auto after = snapshot(dir);
    CHECK(after.size() == run_output_files().size());
    CHECK(after.at("trace.csv") != before.at("trace.csv"));
    CHECK(after.at("input.svg") != before.at("input.svg"));
}

TEST_CASE("a sweep writes all its files or none, and drops the heatmaps of an earlier sweep") {
    const auto dir = fresh_dir("mixed_sweep");
    const std::string config = (configs / "quick_case_i.conf").string();
    const std::vector<std::string> two_periods{"--sweep",      "--config",  config,         "--out", dir.string(),
                                               "--d1-offsets", "0:0:1",     "--d2-offsets", "0:0:1", "--t-end",
                                               "40",           "--periods", "0.02,0.04"};
    REQUIRE(app(two_periods).code == exit_ok);
    CHECK(std::filesystem::exists(dir / "sweep_1.svg"));
    CHECK(std::filesystem::exists(dir / "sweep_2.svg"));
    const std::vector<std::string> one_period{"--sweep",    "--config",     config,  "--out",
                                              dir.string(), "--d1-offsets", "0:0:1", "--d2-offsets",
                                              "0:0:1",      "--t-end",      "40"};
    block_with_folder(dir, "sweep.svg");
    const auto before = snapshot(dir);
    const Outcome failed = app(one_period);
    CHECK(failed.code == exit_usage);
    CHECK(snapshot(dir) == before);
    std::filesystem::remove_all(dir / "sweep.svg");
    REQUIRE(app(one_period).code == exit_ok);
    const auto after = snapshot(dir);
    CHECK(after.size() == 2);
    CHECK(after.count("sweep.csv") == 1);
    CHECK(after.count("sweep.svg") == 1);
    CHECK(after.at("sweep.csv") != before.at("sweep.csv"));
}

TEST_CASE("the paper's set is written whole or not at all") {
    const auto dir = fresh_dir("mixed_paper");
    block_with_folder(dir, "index.html");
    const auto before = snapshot(dir);
    const Outcome failed = app({"--paper", "--configs", PIDE_CLI_TEST_PAPER_CONFIGS, "--out", dir.string()});
    CHECK(failed.code == exit_usage);
    CHECK(failed.err.find("index.html") != std::string::npos);
    CHECK(snapshot(dir) == before);
    CHECK_FALSE(std::filesystem::exists(dir / "case_i_open"));
    std::filesystem::remove_all(dir / "index.html");
    const Outcome paper = app({"--paper", "--configs", PIDE_CLI_TEST_PAPER_CONFIGS, "--out", dir.string()});
    REQUIRE(paper.code == exit_ok);
    CHECK(paper.out.find("wrote " + (dir / "index.html").string()) != std::string::npos);
    // index.html, five comparisons, the gains section (K and J surfaces of both cases, three tables),
    // the outlet section's four figures.
    CHECK(snapshot(dir).size() == 11 * run_output_files().size() + 1 + 5 + 4 + 3 + 4);
}

TEST_CASE("a run with --faults: the status column flags the faulty steps, summary.txt names the faults") {
    const auto dir = fresh_dir("faults");
    const std::string spec = "nan:sensors=0-9,t=5,steps=10;dropout:t=6,duration=0.2";
    const Outcome run = app({"--config", (configs / "quick_case_i.conf").string(), "--scenario", "compensated",
                             "--t-end", "20", "--faults", spec, "--out", dir.string()});
    INFO(run.err);
    REQUIRE(run.code == exit_ok);
    std::istringstream trace(read(dir / "trace.csv"));
    std::string row;
    std::getline(trace, row);
    CHECK(row == "t,u_norm,U,u_outlet,status,bad_samples");
    std::map<std::string, std::size_t> flagged;  // "status,bad_samples" -> rows
    while (std::getline(trace, row)) {
        const auto status = row.find(',', row.find(',', row.find(',', row.find(',') + 1) + 1) + 1);
        ++flagged[row.substr(status + 1)];
    }
    CHECK(flagged["1,10"] == 10);  // sensors 0-9 at t = 5, 5.02, ..., 5.18
    CHECK(flagged["2,1"] == 4);    // the outlet from t = 6: bad ...
    CHECK(flagged["6,1"] == 6);    // ... then the safe output, 10 samples in [6, 6.2) in all
    CHECK(flagged["0,0"] == 1001 - 20);
    const std::string summary = read(dir / "summary.txt");
    CHECK(summary.find("flagged_steps = 20\n") != std::string::npos);
    CHECK(summary.find("safe_output_steps = 6\n") != std::string::npos);
    CHECK(summary.find("bad_samples = 110\n") != std::string::npos);
    CHECK(summary.find("faults = " + spec + "\n") != std::string::npos);
    const auto at = summary.find("end_norm = ");
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(summary.substr(at + 11)) < 1e-4);
    const Outcome wrong = app({"--config", (configs / "quick_case_i.conf").string(), "--scenario", "compensated",
                               "--faults", "nan:sensors=0-60,t=5,steps=10", "--out", fresh_dir("faults_bad").string()});
    CHECK(wrong.code == exit_usage);
    CHECK(wrong.err.find("option --faults: item 1 'nan:sensors=0-60,t=5,steps=10': sensor 60 is not one of the 51 "
                         "sensors (0 to 50, 50 = outlet)") != std::string::npos);
}

TEST_CASE("an output folder that is a dangling link is named as such, and nothing is written") {
    const OutsideDir outside("dangling");
    std::filesystem::create_directories(outside.path);
    const auto link = outside.path / "dangling";
    std::filesystem::create_symlink(outside.path / "missing", link);
    for (const auto& out : {link, link / "sub"}) {
        CAPTURE(out);
        const Outcome run = app({"--config", (configs / "quick_case_i.conf").string(), "--scenario", "open", "--t-end",
                                 "0.2", "--out", out.string()});
        CHECK(run.code == exit_usage);
        CHECK(run.err.find("cannot write '" + out.string() + "': '" + link.string() + "' is a symbolic link to '" +
                           (outside.path / "missing").string() + "', which does not exist") != std::string::npos);
        CHECK(run.err.find("File exists") == std::string::npos);
    }
    CHECK_FALSE(std::filesystem::exists(outside.path / "missing"));
}
