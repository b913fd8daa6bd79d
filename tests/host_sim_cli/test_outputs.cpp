#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "pide/host_sim/csv_output.hpp"
#include "pide/host_sim/index_page.hpp"
#include "pide/host_sim/output_set.hpp"
#include "pide/host_sim/run_plots.hpp"
#include "pide/host_sim/run_summary.hpp"
#include "pide/host_sim/sweep_outputs.hpp"
#include "pide/gains/atomic_file.hpp"
#include "synthetic_run.hpp"
#include "xml_check.hpp"

using namespace pide::host_sim;
using pide::host_sim::test::synthetic_run;
using pide::plot::test::count_elements;
using pide::plot::test::elements_with_text;
using pide::plot::test::find_elements;
using pide::plot::test::xml_problem;

namespace {

std::vector<std::vector<double>> parse_csv(const std::string& text, std::string& header) {
    std::istringstream in(text);
    std::getline(in, header);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<double> row;
        std::istringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

}  // namespace

TEST_CASE("trace.csv: header, one row per period, values round trip") {
    auto run = synthetic_run(0.01, 3.0, 2.0, 11, 6);
    run.trace[37].status = 6;
    run.trace[37].bad_samples = 1;
    run.trace[74].status = 0xffffffffu;  // integers, printed exactly
    run.trace[74].bad_samples = 1001;
    std::string header;
    const std::string csv = trace_csv(run);
    const auto rows = parse_csv(csv, header);
    CHECK(header == "t,u_norm,U,u_outlet,status,bad_samples");
    CHECK(csv.find(",4294967295,1001\n") != std::string::npos);
    REQUIRE(rows.size() == 301);
    CHECK(rows[37][4] == 6.0);
    CHECK(rows[37][5] == 1.0);
    CHECK(rows[38][4] == 0.0);
    for (std::size_t k = 0; k < rows.size(); k += 37) {
        REQUIRE(rows[k].size() == 6);
        const double t = 0.01 * static_cast<double>(k);
        CHECK(rows[k][0] == doctest::Approx(t).epsilon(1e-9));
        CHECK(rows[k][1] == doctest::Approx(run.trace[k].u_norm).epsilon(1e-8));
        CHECK(rows[k][2] == doctest::Approx(std::sin(t)).epsilon(1e-8));
        CHECK(rows[k][3] == doctest::Approx(std::cos(t)).epsilon(1e-8));
    }
}

TEST_CASE("field.csv: header t,x,u and nt x nx rows, time outermost") {
    const auto run = synthetic_run(0.01, 3.0, 2.0, 11, 6);
    std::string header;
    const auto rows = parse_csv(field_csv(run.field), header);
    CHECK(header == "t,x,u");
    REQUIRE(rows.size() == 66);
    CHECK(rows[0][0] == 0.0);
    CHECK(rows[5][1] == doctest::Approx(1.0));
    CHECK(rows[6][0] == doctest::Approx(0.3));
    CHECK(rows[6][1] == 0.0);
    CHECK(rows[65][2] == doctest::Approx(4.0 * std::sin(2.0 * std::numbers::pi * (1.0 - 3.0))).epsilon(1e-6));
    auto broken = run.field;
    broken.u.pop_back();
    CHECK_THROWS_AS(field_csv(broken), std::invalid_argument);
}

TEST_CASE("summary: peak, one period after t_F, end, max |U|") {
    const auto run = synthetic_run(0.01, 6.0, 4.0, 11, 6);
    const RunSummary s = summarize(run, 0.01);
    CHECK(s.peak_norm == 5.0);
    CHECK(s.peak_time_s == doctest::Approx(1.0));
    CHECK(s.after_tf_time_s == doctest::Approx(4.01));
    CHECK(s.after_tf_norm == doctest::Approx(1e-3 * std::exp(-4.01)));
    CHECK(s.after_tf_ratio() == doctest::Approx(1e-3 * std::exp(-4.01) / 5.0));
    CHECK(s.end_time_s == doctest::Approx(6.0));
    CHECK(s.end_norm == doctest::Approx(1e-3 * std::exp(-6.0)));
    CHECK(s.max_abs_input == doctest::Approx(1.0).epsilon(1e-4));  // sin t reaches 1 near t = pi/2
    CHECK(s.plant_grid == 123);
    const std::string text = summary_text(s);
    CHECK(text.find("peak_norm = 5\n") != std::string::npos);
    CHECK(text.find("plant_grid = 123\n") != std::string::npos);
    const RunSummary short_run = summarize(synthetic_run(0.01, 3.0, 4.0, 3, 3), 0.01);
    CHECK(std::isnan(short_run.after_tf_norm));
}

TEST_CASE("summary: max ||u|| after the transit past t_fin, max |U| after the quiet time") {
    auto run = synthetic_run(0.01, 6.0, 4.0, 11, 6);
    run.state_delay_s = 2.0;  // the exact loop's input is zero from 1 + D2 = 3 (4 with outlet feedback)
    for (pide::sim::TraceRow& row : run.trace) {
        if (row.t_s > 2.995) row.input *= 1e-2;
        if (row.t_s > 2.995 && row.t_s < 3.995) row.input = 0.5;
    }
    const RunSummary state = summarize(run, 0.01);
    CHECK(state.max_after_transit_norm == doctest::Approx(1e-3 * std::exp(-5.0)));
    CHECK(state.after_transit_ratio() == doctest::Approx(1e-3 * std::exp(-5.0) / 5.0));
    CHECK(state.max_input_after == doctest::Approx(0.5));
    CHECK(state.input_after_ratio() == doctest::Approx(0.5 / state.max_abs_input));
    const std::string text = summary_text(state);
    CHECK(text.find("max_after_transit_over_peak = ") != std::string::npos);
    CHECK(text.find("max_input_after_over_peak = ") != std::string::npos);

    run.has_observer_error = true;  // outlet feedback: t_fin = 1 + t_F = 5, quiet from 2 + D2 = 4
    const RunSummary outlet = summarize(run, 0.01);
    CHECK(outlet.max_after_transit_norm == doctest::Approx(1e-3 * std::exp(-6.0)));
    CHECK(outlet.max_input_after == doctest::Approx(1e-2).epsilon(1e-4));  // |sin t| reaches 1 near 3 pi/2

    const RunSummary short_run = summarize(synthetic_run(0.01, 4.5, 4.0, 3, 3), 0.01);
    CHECK(std::isnan(short_run.max_after_transit_norm));
}

TEST_CASE("run plots are well formed and carry the caption, units and t_F (compensated only)") {
    const auto run = synthetic_run(0.001, 30.0, 4.0, 601, 51);
    const RunPlots plots = make_run_plots(run, "case <i> & co", pide::sim::Scenario::compensated);
    for (const std::string* svg : {&plots.field_map_svg, &plots.field_surface_svg, &plots.norm_svg, &plots.input_svg}) {
        CHECK(xml_problem(*svg).empty());
        CHECK(svg->find("case &lt;i&gt; &amp; co") != std::string::npos);
        CHECK(svg->size() < 1200000);  // worst case: a wave that never merges colours
        CHECK(elements_with_text(*svg, "text", "t [s]").size() == 1);
    }
    CHECK(elements_with_text(plots.norm_svg, "text", "||u(t)|| [-] (L2 over x)").size() == 1);
    CHECK(elements_with_text(plots.input_svg, "text", "U(t) [-]").size() == 1);
    CHECK(elements_with_text(plots.field_map_svg, "text", "x [-]").size() == 1);
    CHECK(elements_with_text(plots.field_surface_svg, "text", "x [-]").size() == 1);
    CHECK(plots.norm_svg.find("t_F = 4") != std::string::npos);
    CHECK(plots.input_svg.find("t_F = 4") != std::string::npos);
    CHECK(plots.field_map_svg.find("t_F = 4") != std::string::npos);
    // 30001 trace points, decimated to a few per pixel column.
    CHECK(plots.norm_svg.size() < 60000);

    const RunPlots open = make_run_plots(run, "open", pide::sim::Scenario::open);
    for (const std::string* svg : {&open.field_map_svg, &open.field_surface_svg, &open.norm_svg, &open.input_svg})
        CHECK(svg->find("t_F") == std::string::npos);
    const RunPlots nominal = make_run_plots(run, "nominal", pide::sim::Scenario::nominal);
    CHECK(nominal.norm_svg.find("t_F") == std::string::npos);
}

TEST_CASE("the pictures show where ||u|| is above 1e-3 of its peak, and say which part of the run they show") {
    const auto run = synthetic_run(0.01, 30.0, 4.0, 601, 51);
    // The synthetic ||u||: peak 5 at t = 1; exp(-t) >= exp(-4) > 5e-3 up to t_F = 4, then 1e-3 exp(-t):
    // quiet from the first sample after t_F, 4.01; the window adds 1 s and rounds up: 6 s.
    CHECK(quiet_from_s(run) == doctest::Approx(4.01));
    CHECK(plot_window_end_s(run) == 6.0);
    CHECK(plot_window_end_s(run, 7.5) == 8.0);    // at least to a marker
    CHECK(plot_window_end_s(run, 99.0) == 30.0);  // never past the run
    const RunPlots plots = make_run_plots(run, "c", pide::sim::Scenario::compensated);
    const std::string span = "0 \u2264 t \u2264 6 s of 30 s";
    for (const std::string* svg : {&plots.field_map_svg, &plots.field_surface_svg, &plots.norm_svg, &plots.input_svg})
        CHECK(svg->find(span) != std::string::npos);
    CHECK(plots.field_map_svg.find("field.csv: the whole run") != std::string::npos);
    // 601 x 51 samples every 0.05 s, cut at 6 s: 121 x 51, thinned to 121 x 26 nodes: 120 x 25 cells,
    // plus floor and two walls.
    CHECK(count_elements(plots.field_surface_svg, "polygon") == 120 * 25 + 3);
    CHECK(elements_with_text(plots.field_surface_svg, "text", "6").size() == 1);
    CHECK(elements_with_text(plots.field_surface_svg, "text", "30").empty());

    // A plain exponential decay: below 1e-3 of the peak 1 from ln(1000) = 6.908 on.
    auto decay = run;
    for (auto& row : decay.trace) row.u_norm = std::exp(-row.t_s);
    CHECK(quiet_from_s(decay) == doctest::Approx(6.91));
    CHECK(plot_window_end_s(decay) == std::ceil(6.91 + 0.2 * 6.91));
    // A norm that never settles (the open loop): the whole run.
    auto growing = run;
    for (auto& row : growing.trace) row.u_norm = std::exp(0.1 * row.t_s);
    CHECK(plot_window_end_s(growing) == 30.0);
    const RunPlots open = make_run_plots(growing, "c", pide::sim::Scenario::open);
    CHECK(open.norm_svg.find("0 \u2264 t \u2264 30 s") != std::string::npos);
    CHECK(open.norm_svg.find(" of 30 s") == std::string::npos);
    CHECK(open.input_svg.find("U(t) = 0 for all t: open loop") != std::string::npos);
}

TEST_CASE("a field growing by decades gets a signed log colour map, labelled, and a decaying one stays linear") {
    auto growing = synthetic_run(0.01, 30.0, 4.0, 601, 51);      // |u| grows from 1 to 31
    for (auto& row : growing.trace) row.u_norm = 1.0 + row.t_s;  // and never settles: the whole run is shown
    const FieldColouring c = field_colouring(field_grid(growing.field));
    CHECK(c.mapping == pide::plot::ValueMapping::signed_log);
    CHECK(c.linear_below == doctest::Approx(1.0 / 20.0).epsilon(1e-3));
    const RunPlots plots = make_run_plots(growing, "c", pide::sim::Scenario::open);
    CHECK(plots.field_map_svg.find("signed log colour scale") != std::string::npos);
    CHECK(count_elements(plots.field_map_svg, "tspan") >= 2);  // +-10^k on the colour bar

    auto decaying = growing;
    for (std::size_t i = 0; i < decaying.field.t_s.size(); ++i) {
        for (std::size_t j = 0; j < decaying.field.x.size(); ++j)
            decaying.field.u[i * decaying.field.x.size() + j] /=
                (1.0 + decaying.field.t_s[i]) * (1.0 + decaying.field.t_s[i]);
    }
    CHECK(field_colouring(field_grid(decaying.field)).mapping == pide::plot::ValueMapping::linear);
    const RunPlots linear = make_run_plots(decaying, "c", pide::sim::Scenario::compensated);
    CHECK(linear.field_map_svg.find("signed log") == std::string::npos);
}

TEST_CASE("index page is well formed, escaped, and links every plot, the sources and the sections") {
    IndexPage page;
    page.intro = "intro with int_x^1 & <tags>";
    page.sources.push_back({"Configurations", {{"../configs/a.conf", "a.conf"}, {"../configs/b.conf", "b.conf"}}});
    page.sources.push_back({"Gain tables", {{"gains/", "gains/"}}});
    for (const char* folder : {"case_i_open", "case_ii_compensated"}) {
        page.runs.push_back({folder, std::string(folder) + " <caption>", "T = 0.001 & 101 sensors",
                             summarize(synthetic_run(0.01, 6.0, 4.0, 3, 3), 0.01),
                             std::string(folder) == "case_ii_compensated"});
    }
    page.comparisons = {{"cmp.svg", "a comparison"}};
    page.sections.push_back({"gains",
                             "Gains",
                             "The kernels.",
                             {{"case (i)", {{"gains/case_i/J1.csv", "J1.csv"}}}},
                             {{"gains_K_case_i.svg", "K"}}});
    const std::string html = index_html(page);
    CHECK(xml_problem(html).empty());
    CHECK(html.find("intro with int_x^1 &amp; &lt;tags&gt;") != std::string::npos);
    CHECK(count_elements(html, "img") == 1 + 1 + 4 * 2);
    for (const char* file :
         {"case_i_open/norm.svg", "case_i_open/input.svg", "case_i_open/field_map.svg", "case_i_open/field_surface.svg",
          "case_ii_compensated/trace.csv", "cmp.svg", "gains_K_case_i.svg"}) {
        CAPTURE(file);
        CHECK(html.find(std::string("\"") + file + "\"") != std::string::npos);
    }
    std::set<std::string> hrefs;
    for (const auto& a : find_elements(html, "a")) hrefs.insert(a.attribute("href"));
    for (const char* href : {"../configs/a.conf", "../configs/b.conf", "gains/", "gains/case_i/J1.csv", "#gains",
                             "#comparisons", "#case_i_open"}) {
        CAPTURE(href);
        CHECK(hrefs.count(href) == 1);
    }
    CHECK(find_elements(html, "h2").size() == 2 + 1 + 2);  // key numbers, comparisons, gains, the runs
    CHECK(elements_with_text(html, "li", "case (i): J1.csv").size() == 1);
    // t_F is mentioned in the captions of the compensated run only (text as written: escaped).
    CHECK(elements_with_text(html, "figcaption", "||u(t)||, case_i_open &lt;caption&gt; (log axis)").size() == 1);
    CHECK(elements_with_text(html, "figcaption", "||u(t)||, case_ii_compensated &lt;caption&gt; (log axis, t_F dashed)")
              .size() == 1);
    CHECK(html.find("case_i_open &lt;caption&gt; (colour map, t_F") == std::string::npos);
    CHECK(count_elements(html, "tr") == 3);
}

TEST_CASE("sweep outputs: csv rows and one heatmap per period") {
    pide::sim::SweepResult result;
    for (const double period : {0.02, 0.01}) {
        for (const double d1 : {-0.1, 0.0, 0.1}) {
            for (const double d2 : {-0.1, 0.1}) {
                const double growth = 0.9 + d1 + d2;
                const auto verdict = growth <= 0.95 ? pide::sim::Verdict::accepted
                                     : d1 > 0.0     ? pide::sim::Verdict::inconclusive
                                                    : pide::sim::Verdict::rejected;
                result.points.push_back({period, d1, d2, growth, verdict});
            }
        }
    }
    std::string header;
    const auto rows = parse_csv(sweep_csv(result), header);
    CHECK(header == "period,d1_offset,d2_offset,growth_per_unit_time,accepted,conclusive");
    REQUIRE(rows.size() == 12);
    CHECK(rows[11][0] == 0.01);
    CHECK(rows[11][3] == doctest::Approx(1.1));
    CHECK(rows[11][4] == 0.0);
    CHECK(rows[11][5] == 0.0);  // inconclusive
    CHECK(rows[3][4] == 0.0);   // 0.02, 0, 0.1: rejected
    CHECK(rows[3][5] == 1.0);
    CHECK(rows[0][4] == 1.0);
    CHECK(rows[0][5] == 1.0);
    const auto plots = sweep_plots(result, "x.conf", 0.95);
    REQUIRE(plots.size() == 2);
    for (const char* label :
         {"D1 offset (plant - design) [s]", "D2 offset (plant - design) [s]", "growth factor per s [-]"})
        CHECK(elements_with_text(plots[0].svg, "text", label).size() == 1);
    CHECK(plots[0].svg.find("saturation") == std::string::npos);
    CHECK(plots[0].file == "sweep_1.svg");
    CHECK(plots[1].file == "sweep_2.svg");
    CHECK(plots[1].period_s == 0.01);
    for (const auto& p : plots) {
        CHECK(xml_problem(p.svg).empty());
        CHECK(p.svg.find(">1.1?<") != std::string::npos);  // the inconclusive point (0.1, 0.1), marked
        CHECK(p.svg.find("1 inconclusive") != std::string::npos);
        std::size_t rings = 0;
        for (const auto& circle : find_elements(p.svg, "circle"))
            rings += circle.attribute("stroke-dasharray") == "2 2";
        CHECK(rings == 1);
    }
    auto saturated = result;
    saturated.saturation_removed = true;
    for (const auto& p : sweep_plots(saturated, "x.conf", 0.95))
        CHECK(p.svg.find("linear loop (saturation not applied)") != std::string::npos);
    pide::sim::SweepResult single;
    single.points = {result.points.begin(), result.points.begin() + 6};
    CHECK(sweep_plots(single, "x.conf", 0.95).at(0).file == "sweep.svg");
    single.points.pop_back();
    CHECK_THROWS_AS(sweep_plots(single, "x.conf", 0.95), std::invalid_argument);
}

namespace {

std::filesystem::path scratch_dir(const std::string& name) {
    const auto dir = std::filesystem::path(PIDE_CLI_TEST_SCRATCH) / name;
    std::filesystem::remove_all(dir);
    return dir;
}

std::string file_text(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> entries(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
        names.push_back(std::filesystem::relative(entry.path(), dir).string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

TEST_CASE("output set: nothing reaches DIR before commit, nested names and their folders after it") {
    const auto dir = scratch_dir("set_nested");
    {
        OutputSet set(dir);
        pide::gains::write_file_atomic(set.staging() / "a.txt", "a");
        pide::gains::write_file_atomic(set.staging() / "run" / "b.txt", "b");
        CHECK_FALSE(std::filesystem::exists(dir / "a.txt"));
        set.commit();
    }
    CHECK(entries(dir) == std::vector<std::string>{"a.txt", "run", "run/b.txt"});
    CHECK(file_text(dir / "run" / "b.txt") == "b");
    {
        OutputSet abandoned(dir);
        pide::gains::write_file_atomic(abandoned.staging() / "a.txt", "new");
    }  // never committed: DIR as it was, no scratch folder
    CHECK(entries(dir) == std::vector<std::string>{"a.txt", "run", "run/b.txt"});
    CHECK(file_text(dir / "a.txt") == "a");
}

TEST_CASE("output set: a target that cannot take a file leaves DIR untouched") {
    const auto dir = scratch_dir("set_blocked");
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "a.txt") << "old a";
    std::ofstream(dir / "run") << "a file where the set needs a folder";
    OutputSet set(dir);
    pide::gains::write_file_atomic(set.staging() / "a.txt", "new a");
    pide::gains::write_file_atomic(set.staging() / "new_folder" / "c.txt", "c");
    pide::gains::write_file_atomic(set.staging() / "run" / "b.txt", "b");
    try {
        set.commit();
        FAIL("no error");
    } catch (const pide::gains::OutputError& e) {
        CHECK(std::string(e.what()).find("is not a folder") != std::string::npos);
        CHECK(std::string(e.what()).find("keeps its earlier files") != std::string::npos);
    }
    CHECK(file_text(dir / "a.txt") == "old a");
    CHECK_FALSE(std::filesystem::exists(dir / "new_folder"));
}

TEST_CASE("output set: claimed stale files of an earlier set go, other files stay") {
    const auto dir = scratch_dir("set_claims");
    std::filesystem::create_directories(dir / "old.keep");
    for (const char* name : {"old_1.svg", "old_2.svg", "notes.txt"}) std::ofstream(dir / name) << name;
    OutputSet set(dir);
    set.claim([](const std::string& name) { return name.starts_with("old_") || name == "old.keep"; });
    pide::gains::write_file_atomic(set.staging() / "old_1.svg", "new");
    set.commit();
    CHECK(entries(dir) == std::vector<std::string>{"notes.txt", "old.keep", "old_1.svg"});  // folders never claimed
    CHECK(file_text(dir / "old_1.svg") == "new");
}

TEST_CASE("output set: the next set finishes a commit a killed host_sim left and removes its scratch folders") {
    const auto dir = scratch_dir("set_recovery");
    std::filesystem::create_directories(dir / ".host_sim-new-1-0");
    std::ofstream(dir / "a.txt") << "old a";
    std::ofstream(dir / "b.txt") << "old b";
    std::ofstream(dir / "stale.svg") << "old";
    // A killed commit: a.txt already renamed into place, b.txt still in the scratch folder.
    const auto staging = dir / ".host_sim-new-1-0";
    std::ofstream(staging / "b.txt") << "new b";
    std::ofstream(dir / "a.txt") << "new a";
    std::ofstream(dir / ".host_sim-journal") << "pide output journal 1\nremove\n"
                                             << (dir / "stale.svg").string() << "\nrename\n"
                                             << (staging / "a.txt").string() << "\n"
                                             << (dir / "a.txt").string() << "\nrename\n"
                                             << (staging / "b.txt").string() << "\n"
                                             << (dir / "b.txt").string() << "\nend\n";
    // Scratch folders of processes that no longer run (a reaped child's id), one of an
    // earlier version's move-aside, one of a process that runs (pid 1), kept.
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    const std::string dead = std::to_string(child);
    std::filesystem::create_directories(dir / (".host_sim-new-" + dead + "-3") / "run");
    std::filesystem::create_directories(dir / (".host_sim-old-" + dead + "-0"));
    std::vector<std::string> notes;
    {
        OutputSet set(dir, &notes);
        CHECK(entries(dir) == std::vector<std::string>{".host_sim-new-1-0",
                                                       std::filesystem::relative(set.staging(), dir).string(), "a.txt",
                                                       "b.txt"});
    }
    CHECK(file_text(dir / "a.txt") == "new a");
    CHECK(file_text(dir / "b.txt") == "new b");
    REQUIRE(notes.size() == 3);
    CHECK(notes[0].find("completed the interrupted commit recorded in") != std::string::npos);
    CHECK(notes[0].find("(1 files moved into place, 1 earlier files removed)") != std::string::npos);
    CHECK(notes[1].find(".host_sim-new-" + dead + "-3', left by a killed run") != std::string::npos);
    CHECK(notes[2].find(".host_sim-old-" + dead + "-0', left by a killed run") != std::string::npos);
    CHECK(repair_output_dir(dir).empty());
}
