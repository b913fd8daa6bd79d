// The outlet-feedback generation: settings and filter lengths against the bulk of the
// continuous observer (1 + D2 and 2 + D1 + T), k_u[0] against the kernel, the CSV files
// against closed forms of P (P(0, y) = 0, P(x, x) = -\int_0^x f(s, s) ds), the report and
// the summary line, and the table budget before and after the filters.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pide/gains/gains.hpp"

namespace {

using pide::gains::Config;
using pide::gains::ConfigError;
using pide::gains::Generated;

std::size_t lags(double seconds, double period_s) { return static_cast<std::size_t>(std::lround(seconds / period_s)); }

/// -\int_0^x exp(s + s^2) ds, composite Simpson on 4000 intervals (error about 1e-13).
double diagonal_p(double x) {
    constexpr int kIntervals = 4000;
    const double h = x / kIntervals;
    double sum = 0.0;
    for (int i = 0; i <= kIntervals; ++i) {
        const double s = i * h;
        const double weight = i == 0 || i == kIntervals ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
        sum += weight * std::exp(s + s * s);
    }
    return -sum * h / 3.0;
}

std::vector<std::vector<double>> rows_of(const std::string& text, std::string& header) {
    std::istringstream in(text);
    std::getline(in, header);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<double> row;
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
        rows.push_back(row);
    }
    return rows;
}

const Generated& case_i() {
    static const Generated generated = pide::gains::generate(pide::gains::load_config(PIDE_OUTLET_CASE_I_CONFIG));
    return generated;
}

const std::string kSmall =
    "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 0.5\nD2 = 0.3\nperiod = 0.05\ngrid = 40\nfeedback = outlet\n";

}  // namespace

TEST_CASE("outlet generation: settings, the two filters at their bulk, the gain grid, the implicit term") {
    const Generated& g = case_i();
    const Config& config = g.config;
    const double t = config.period_s, d1 = config.input_delay_s, d2 = config.state_delay_s;
    REQUIRE(g.outlet.has_value());
    CHECK(g.outlet->observer_grid == lags(1.0, t));
    CHECK(g.outlet->gain.grid() == 4 * lags(1.0, t));
    // The continuous observer forgets a source one time unit after it acts; on the
    // jump-corrected outlet the input acts until 2 + D1 + T.
    CHECK(g.filter.k_y.size() == lags(1.0 + d2, t) + 1);
    CHECK(g.filter.k_u.size() == lags(2.0 + d1, t) + 2);
    CHECK(g.outlet->outlet_jump_lag == lags(1.0 + d1, t));
    CHECK(g.outlet->y_window.dropped_tail <= config.filter_tolerance);
    CHECK(g.outlet->u_window.dropped_tail <= config.filter_tolerance);
    for (const pide::GainsTableSpec& spec : pide::kGainsTables)
        if (spec.group != pide::TableGroup::filter && spec.group != pide::TableGroup::history)
            CHECK(g.table(spec.table).empty());

    const pide::GainsSettings s = pide::gains::gains_settings(g);
    CHECK(s.feedback == pide::Feedback::outlet);
    CHECK(s.sensor_count == 1);
    CHECK(s.reconstruction_factor == 1);
    CHECK_FALSE(s.source_correction);
    CHECK(s.outlet_filter_count == g.filter.k_y.size());
    CHECK(s.input_filter_count == g.filter.k_u.size());
    CHECK(s.outlet_jump_lag == lags(1.0 + d1, t));
    CHECK(pide::check_gains_settings(s).ok());
    CHECK(pide::gains::law_shape(g).tap_count() == g.filter.k_y.size() + g.filter.k_u.size() - 1);
    // Without the generation the lengths are unknown (0), which the contract refuses.
    CHECK(pide::check_gains_settings(pide::gains::gains_settings(config)).rule ==
          pide::GainsRule::filter_length_invalid);

    // k_u[0]: the hold law's weight of U_k, half of its weight at t_{k+1}^- on the mean of U_k and U_{k-1}:
    // (T w_0 J(0, 0) + T w_1 J(T/D1, 0) / 2) / 2 with the alternative extended Simpson weights 17/48, 59/48.
    const auto& solution = g.solve.solution;
    const double expected = 0.5 * (t * 17.0 / 48.0 * solution.j0(0.0) + 0.5 * t * 59.0 / 48.0 * solution.j0(t / d1));
    CHECK(g.filter.k_u[0] == doctest::Approx(expected).epsilon(1e-12));
}

TEST_CASE("outlet generation: CSV files P1, P (closed forms of P), KY, KU") {
    const Generated& g = case_i();
    const auto files = pide::gains::csv_files(g);
    std::map<std::string, std::string> by_name(files.begin(), files.end());
    CHECK(by_name.size() == 6);
    for (const char* name : {"K.csv", "J.csv", "P1.csv", "P.csv", "KY.csv", "KU.csv"}) CHECK(by_name.count(name) == 1);
    for (const std::string& name : std::vector<std::string>{"K.csv", "J.csv", "P1.csv", "P.csv", "KY.csv", "KU.csv"}) {
        bool listed = false;
        for (const std::string& reserved : pide::gains::csv_file_names()) listed = listed || reserved == name;
        CHECK(listed);
    }
    const std::size_t m = g.outlet->gain.grid();

    std::string header;
    const auto p1 = rows_of(by_name["P1.csv"], header);
    CHECK(header == "x,p");
    REQUIRE(p1.size() == m + 1);
    for (std::size_t i = 0; i <= m; ++i) {
        CHECK(p1[i][0] == static_cast<double>(i) / static_cast<double>(m));
        CHECK(p1[i][1] == g.outlet->gain.injection_node(i));
    }
    CHECK(p1.front()[1] == 0.0);                                             // p(0) = -P(0, 1) = 0
    CHECK(p1.back()[1] == doctest::Approx(-diagonal_p(1.0)).epsilon(1e-4));  // p(1) = -P(1, 1) = \int_0^1 f(s, s) ds

    const auto surface = rows_of(by_name["P.csv"], header);
    CHECK(header == "x,y,value");
    const std::size_t n = pide::gains::kSurfaceIntervals;
    REQUIRE(surface.size() == (n + 1) * (n + 2) / 2);
    for (const auto& row : surface) {
        const double x = row[0], y = row[1], value = row[2];
        CHECK(x <= y);
        if (x == 0.0) CHECK(value == 0.0);
        if (x == y) CHECK(value == doctest::Approx(diagonal_p(x)).epsilon(1e-4));
        // On the gain's nodes (m is a multiple of the surface's 40) the value is the node's.
        const auto i = static_cast<std::size_t>(std::lround(x * static_cast<double>(m)));
        const auto j = static_cast<std::size_t>(std::lround(y * static_cast<double>(m)));
        CHECK(value == doctest::Approx(g.outlet->gain.kernel_node(i, j)).epsilon(1e-13));
    }

    for (const auto& [name, filter] :
         {std::pair{std::string("KY.csv"), &g.filter.k_y}, std::pair{std::string("KU.csv"), &g.filter.k_u}}) {
        const auto rows = rows_of(by_name[name], header);
        CHECK(header == "lag,value");
        REQUIRE(rows.size() == filter->size());
        for (std::size_t l = 0; l < rows.size(); ++l) {
            CHECK(rows[l][0] == doctest::Approx(static_cast<double>(l) * g.config.period_s).epsilon(1e-15));
            CHECK(rows[l][1] == (*filter)[l]);
        }
    }
}

TEST_CASE("outlet generation: report fields, summary line and header constants") {
    // history_sums = exponential: with the default, auto, windows of 300 taps are cheaper as dot products.
    static const Generated g = [] {
        pide::gains::Config config = pide::gains::load_config(PIDE_OUTLET_CASE_I_CONFIG);
        config.history_sums = pide::gains::HistorySumsSetting::exponential;
        return pide::gains::generate(config);
    }();
    const std::size_t ly = g.filter.k_y.size(), lu = g.filter.k_u.size();
    const std::string report = pide::gains::report_json(g);
    MESSAGE(report);
    auto has = [&](const std::string& text) {
        const bool found = report.find(text) != std::string::npos;
        if (!found) MESSAGE("missing in the report: " << text);
        return found;
    };
    CHECK(has("\"feedback\": \"outlet\",\n"));
    CHECK(has("\"observer_grid\": 100,\n"));
    CHECK(has("\"gain_grid\": 400,\n"));
    CHECK(has("\"observer_rank\": 1,\n"));  // exp(x + y^2) = exp(x) exp(y^2)
    CHECK(has("\"filter_tolerance\": 1e-04,\n"));
    CHECK(has("\"outlet_filter\": {\"taps\": 301, \"window_s\": 3, \"bulk_taps\": 301, \"dropped_tail\": "));
    CHECK(has(
        "\"input_filter\": {\"taps\": 302, \"window_s\": 3.0100000000000002, \"bulk_taps\": 302, \"dropped_tail\": "));
    CHECK(has("\"outlet_jump_lag\": 200,\n"));
    const std::size_t hy = g.history.outlet.size(), hu = g.history.input.size();
    CHECK(has("\"k_y\": 301, \"k_u\": 302, \"outlet_history_sums\": " + std::to_string(hy) +
              ", \"input_history_sums\": " + std::to_string(hu) + ", \"jump_correction\": 0}"));
    CHECK(has("\"table_bytes\": " + std::to_string((ly + lu + hy + hu) * sizeof(float)) + ",\n"));
    CHECK(has("\"history_sums\": \"exponential\",\n"));
    CHECK(has("\"history_sums_setting\": \"exponential\",\n"));
    CHECK(has("\"taps_per_step\": " + std::to_string(ly + lu - 1) + "\n}"));
    CHECK(has("\"reconstruction_factor\": 1,\n"));

    const std::string summary = pide::gains::generation_summary(g);
    MESSAGE(summary);
    CHECK(summary.find(", outlet filters k_y 301 + k_u 302 taps (3 s + 3.01 s), " + std::to_string(603 + hy + hu) +
                       " table entries, 602 taps per step, " + std::to_string(4 * (603 + hy + hu)) +
                       " of 262144 table bytes") != std::string::npos);
    std::size_t poles = 0, segments = 0;
    for (const auto* fit : {&g.history.outlet_fit, &g.history.input_fit}) {
        for (const auto& s : fit->segments) poles += s.order();
        segments += fit->segments.size();
    }
    CHECK(poles >= 1);
    CHECK(
        summary.find(" table bytes, exponential history sums: " + std::to_string(poles) + " poles in " +
                     std::to_string(segments) + " segments, " +
                     std::to_string(g.history.outlet_fit.direct_lags.size() + g.history.input_fit.direct_lags.size()) +
                     " direct taps") != std::string::npos);
    // The default, auto, on the same plant: no fitted segment beats its dot product.
    const std::string automatic = pide::gains::report_json(case_i());
    CHECK(automatic.find("\"history_sums\": \"direct\",\n") != std::string::npos);
    CHECK(automatic.find("\"history_sums_setting\": \"auto\",\n") != std::string::npos);
    CHECK(automatic.find("cheaper as a dot product") != std::string::npos);
    CHECK(pide::gains::generation_summary(case_i()).find(", history sums as dot products (") != std::string::npos);

    const std::string header = pide::gains::header_text(g);
    for (const std::string line :
         {"// Gain tables for pide::OutletController, generated by gains_gen. Do not edit.\n",
          "inline constexpr std::size_t sensor_count = 1;", "inline constexpr std::size_t reconstruction_factor = 1;",
          "inline constexpr ::pide::Feedback feedback = ::pide::Feedback::outlet;",
          "inline constexpr std::size_t outlet_filter_count = 301;",
          "inline constexpr std::size_t input_filter_count = 302;",
          "inline constexpr std::size_t outlet_jump_lag = 200;", "inline constexpr std::size_t spatial_node_count = 0;",
          "//   feedback=outlet\n"})
        CHECK_MESSAGE(header.find(line) != std::string::npos, line);
}

TEST_CASE("outlet generation: the table budget refuses the bulk before the solve and the cut filters after it") {
    // Bulk of the small plant: k_y over 1 + D2, k_u over 2 + D1 + T, at T = 0.05, 4-byte floats.
    const std::size_t bulk_y = lags(1.3, 0.05) + 1, bulk_u = lags(2.5, 0.05) + 2;
    const std::size_t bulk_bytes = (bulk_y + bulk_u) * sizeof(float);
    REQUIRE(bulk_bytes == 316);
    const auto config = [&](std::size_t budget, const std::string& extra) {
        // The budget of the filters alone (the exponential history sums would add their own tables).
        return pide::gains::parse_config(
            kSmall + "max_table_bytes = " + std::to_string(budget) + "\n" + extra + "history_sums = direct\n",
            "small.conf");
    };
    {
        const Config short_by_one = config(bulk_bytes - 1, "");
        try {
            pide::gains::check_table_budget(short_by_one);
            FAIL("no error");
        } catch (const ConfigError& error) {
            MESSAGE(error.what());
            CHECK(std::string(error.what())
                      .rfind("small.conf:5: key 'period': value '0.05': the outlet filters would "
                             "take at least 316 bytes (k_y 27 and k_u 52 taps of float",
                             0) == 0);
            CHECK(std::string(error.what()).find("more than max_table_bytes = 315 (line 8)") != std::string::npos);
        }
        const auto bound = pide::gains::table_sizes(short_by_one);
        REQUIRE(bound.has_value());
        CHECK_FALSE(bound->exact);
        CHECK(bound->bytes() > bulk_bytes);
    }
    {
        // A loose tolerance cuts at the bulk: exactly the budget.
        const Config exact = config(bulk_bytes, "filter_tolerance = 0.01\n");
        pide::gains::check_table_budget(exact);
        const Generated g = pide::gains::generate(exact);
        CHECK(g.filter.k_y.size() == bulk_y);
        CHECK(g.filter.k_u.size() == bulk_u);
        CHECK(pide::gains::table_sizes(g).bytes() == bulk_bytes);
        CHECK(pide::gains::table_sizes(g).exact);
        CHECK(pide::gains::table_sizes(g).bytes() <= pide::gains::table_sizes(exact)->bytes());
    }
    {
        // No tail dropped: the filters outgrow their bulk and the budget, found after the solve.
        const Config tight = config(bulk_bytes, "filter_tolerance = 0\n");
        pide::gains::check_table_budget(tight);
        try {
            pide::gains::generate(tight);
            FAIL("no error");
        } catch (const ConfigError& error) {
            MESSAGE(error.what());
            CHECK(std::string(error.what())
                      .rfind("small.conf:9: key 'filter_tolerance': value '0': the outlet filters take ", 0) == 0);
            CHECK(std::string(error.what()).find("their bulk alone takes 316 bytes (k_y 27 and k_u 52 taps)") !=
                  std::string::npos);
        }
    }
}
