// The generated header text: reproducible, complete, and its literals read back exactly.
#include "pide/gains/csv_writer.hpp"
#include "pide/gains/digest.hpp"
#include "pide/gains/generate.hpp"
#include "pide/gains/header_writer.hpp"
#include "pide/gains/number_format.hpp"
#include "pide/gains/report_writer.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "pide/layout.hpp"
#include "pide/project_version.hpp"

namespace {

using pide::gains::Generated;

const std::string kPlant =
    "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 0.5\nD2 = 0.73\nperiod = 0.05\nsensors = 11\ngrid = 20\n";

Generated generate_text(const std::string& text) {
    return pide::gains::generate(pide::gains::parse_config(text, "p.conf"));
}

/// The comma-separated literals between "<name> = {" and "};" (the namespace-level table).
std::vector<std::string> table_literals(const std::string& header, const std::string& name) {
    const std::string opening = "> " + name + " = {";
    const std::size_t start = header.find(opening);
    REQUIRE(start != std::string::npos);
    const std::size_t end = header.find("};", start);
    std::vector<std::string> literals;
    std::string current;
    for (std::size_t i = start + opening.size(); i < end; ++i) {
        const char ch = header[i];
        if (ch == ',') {
            literals.push_back(current);
            current.clear();
        } else if (ch != ' ' && ch != '\n') {
            current += ch;
        }
    }
    REQUIRE(current.empty());
    return literals;
}

template <typename Real>
Real parse(std::string text) {
    if (text.back() == 'f') text.pop_back();
    Real value{};
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    REQUIRE(error == std::errc());
    REQUIRE(end == text.data() + text.size());
    return value;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("header: the same input gives a byte-identical header") {
    const std::string first = pide::gains::header_text(generate_text(kPlant));
    const std::string second = pide::gains::header_text(generate_text(kPlant));
    CHECK(first == second);
    // the same configuration written differently
    const std::string shuffled =
        "# comment\nsensors = 11\nperiod=0.05\ngrid = 20\nD2 = 0.73\nD1 = 0.5\n"
        "f = exp( x + y^2 )\nc = sin(pi*x)\n";
    CHECK(pide::gains::header_text(generate_text(shuffled)) == first);
    CHECK(pide::gains::header_text(generate_text(kPlant + "namespace = other\n")) != first);
}

TEST_CASE("header: float literals read back to the tables rounded to float") {
    const Generated generated = generate_text(kPlant);
    const std::string header = pide::gains::header_text(generated);
    const std::vector<double>* tables[] = {&generated.tables.j1, &generated.tables.g1, &generated.tables.j0};
    const char* names[] = {"j1", "g1", "j0"};
    for (int t = 0; t < 3; ++t) {
        CAPTURE(names[t]);
        const std::vector<std::string> literals = table_literals(header, names[t]);
        REQUIRE(literals.size() == tables[t]->size());
        for (std::size_t i = 0; i < literals.size(); ++i) {
            CHECK(literals[i].back() == 'f');
            CHECK(std::bit_cast<std::uint32_t>(parse<float>(literals[i])) ==
                  std::bit_cast<std::uint32_t>(static_cast<float>((*tables[t])[i])));
        }
    }
}

TEST_CASE("header: double literals read back to the solver's doubles") {
    const Generated generated = generate_text(kPlant + "scalar = double\n");
    const std::string header = pide::gains::header_text(generated);
    CHECK(contains(header, "using Scalar = double;"));
    const std::vector<std::string> literals = table_literals(header, "j0");
    REQUIRE(literals.size() == generated.tables.j0.size());
    for (std::size_t i = 0; i < literals.size(); ++i)
        CHECK(std::bit_cast<std::uint64_t>(parse<double>(literals[i])) ==
              std::bit_cast<std::uint64_t>(generated.tables.j0[i]));
}

TEST_CASE("header: every constant of pide/gains_format.hpp, with its value") {
    const Generated generated = generate_text(kPlant +
                                              "saturation = -4, 2.5\noutput_filter_tau = 0.02\n"
                                              "quadrature = simpson\nnamespace = board::gains\n");
    const std::string header = pide::gains::header_text(generated);
    const std::string digest = pide::gains::hex_digest(pide::gains::config_digest(generated.config));
    for (const std::string& line : {
             std::string("#include \"pide/gains_format.hpp\""),
             std::string("namespace board::gains {"),
             "inline constexpr std::uint32_t format_version = " + std::to_string(pide::kGainsFormatVersion) + "U;",
             "inline constexpr const char* generator_version = \"" + std::string(pide::kProjectVersion) + "\";",
             "inline constexpr std::uint64_t config_digest = " + digest + "ULL;",
             std::string("using Scalar = float;"),
             std::string("inline constexpr double input_delay_s = 0.5;"),
             std::string("inline constexpr double state_delay_s = 0.73;"),
             std::string("inline constexpr double period_s = 0.05;"),
             std::string("inline constexpr std::size_t sensor_count = 11;"),
             std::string("inline constexpr ::pide::Quadrature quadrature = ::pide::Quadrature::simpson;"),
             std::string("inline constexpr double output_filter_tau_s = 0.02;"),
             std::string("inline constexpr bool saturation_enabled = true;"),
             std::string("inline constexpr double saturation_lo = -4.0;"),
             std::string("inline constexpr double saturation_hi = 2.5;"),
             std::string("inline constexpr std::size_t reconstruction_factor = 2;"),
             std::string("inline constexpr std::size_t spatial_node_count = 21;"),
             std::string("inline constexpr std::size_t outlet_lag_count = 16;"),
             std::string("inline constexpr std::size_t input_lag_count = 11;"),
             std::string("inline constexpr bool source_correction = true;"),
             std::string("inline constexpr bool hold_midpoint = false;"),  // D2 = 0.73 is no whole number of periods
             std::string("inline constexpr std::size_t spatial_correction_count = 20;"),  // 2 rows x 10 sensors
             std::string("inline constexpr std::size_t outlet_correction_count = 17;"),   // lags up to 0.78 / 0.05
             std::string("inline constexpr ::pide::Feedback feedback = ::pide::Feedback::state;"),
             std::string("inline constexpr std::size_t outlet_filter_count = 0;"),
             std::string("inline constexpr std::size_t input_filter_count = 0;"),
             std::string("inline constexpr std::size_t outlet_jump_lag = 0;"),
             // history_sums = auto: windows of 6 to 16 lags are cheaper as dot products
             std::string("inline constexpr ::pide::HistorySums history_sums = ::pide::HistorySums::direct;"),
             "inline constexpr std::size_t outlet_history_words = " + std::to_string(generated.history.outlet.size()) +
                 ";",
             "inline constexpr std::size_t input_history_words = " + std::to_string(generated.history.input.size()) +
                 ";",
             std::string("inline constexpr std::array<Scalar, outlet_filter_count> k_y = {\n}"),
             std::string("inline constexpr std::array<Scalar, spatial_correction_count> spatial_correction = {"),
             std::string("inline constexpr std::array<Scalar, outlet_correction_count> outlet_correction = {"),
             std::string("struct Gains {"),
             std::string("    static constexpr std::size_t input_lag_count = ::board::gains::input_lag_count;"),
         }) {
        CAPTURE(line);
        CHECK(contains(header, line));
    }
    CHECK(pide::layout::delay_grid(0.73, 0.05).node_count == 16);  // 14 whole lags + 0 + the end node
    CHECK_FALSE(contains(header, "p.conf"));                       // no paths
}

TEST_CASE("header: source-term correction tables read back, and source_correction = off removes them") {
    const Generated generated = generate_text(kPlant);
    const std::string header = pide::gains::header_text(generated);
    REQUIRE(generated.correction.spatial.size() == 20);
    REQUIRE(generated.correction.outlet.size() == 17);
    const std::vector<std::string> spatial = table_literals(header, "spatial_correction");
    REQUIRE(spatial.size() == generated.correction.spatial.size());
    double largest = 0.0;
    for (std::size_t i = 0; i < spatial.size(); ++i) {
        CHECK(parse<float>(spatial[i]) == static_cast<float>(generated.correction.spatial[i]));
        largest = std::max(largest, std::fabs(generated.correction.spatial[i]));
    }
    CHECK(largest > 0.0);
    const std::vector<std::string> outlet = table_literals(header, "outlet_correction");
    REQUIRE(outlet.size() == generated.correction.outlet.size());
    for (std::size_t i = 0; i < outlet.size(); ++i)
        CHECK(parse<float>(outlet[i]) == static_cast<float>(generated.correction.outlet[i]));

    const Generated off = generate_text(kPlant + "source_correction = off\n");
    const std::string off_header = pide::gains::header_text(off);
    CHECK(off.correction.spatial.empty());
    CHECK(off.correction.outlet.empty());
    CHECK(contains(off_header, "inline constexpr bool source_correction = false;"));
    CHECK(contains(off_header, "inline constexpr std::size_t spatial_correction_count = 0;"));
    CHECK(contains(off_header, "inline constexpr std::size_t outlet_correction_count = 0;"));
    CHECK(off_header != header);
    // without reconstruction there is nothing to correct, whatever the key says
    const Generated point = generate_text(kPlant + "reconstruction = off\nsource_correction = on\n");
    CHECK(point.correction.spatial.empty());
    CHECK(contains(pide::gains::header_text(point), "inline constexpr bool source_correction = false;"));
}

TEST_CASE("header and report: sensor_range and command_limit reach the header's settings and the report") {
    const Generated plain = generate_text(kPlant);
    const std::string plain_header = pide::gains::header_text(plain);
    for (const char* line : {"inline constexpr bool sensor_range_enabled = false;",
                             "inline constexpr bool command_limit_enabled = false;"})
        CHECK(contains(plain_header, line));
    const std::string plain_report = pide::gains::report_json(plain);
    CHECK(contains(plain_report, "\"sensor_range\": null,"));
    CHECK(contains(plain_report, "\"command_limit\": null,"));

    const Generated checked = generate_text(kPlant + "sensor_range = -2.5, 4\ncommand_limit = 0.75\n");
    const std::string header = pide::gains::header_text(checked);
    for (const char* line :
         {"inline constexpr bool sensor_range_enabled = true;", "inline constexpr double sensor_range_lo = -2.5;",
          "inline constexpr double sensor_range_hi = 4.0;", "inline constexpr bool command_limit_enabled = true;",
          "inline constexpr double command_limit = 0.75;"}) {
        CAPTURE(line);
        CHECK(contains(header, line));
    }
    const std::string report = pide::gains::report_json(checked);
    CHECK(contains(report, "\"saturation\": null,"));
    CHECK(contains(report, "\"sensor_range\": [-2.5, 4],"));
    CHECK(contains(report, "\"command_limit\": 0.75,"));
    const pide::GainsSettings settings = pide::gains::gains_settings(checked.config);
    CHECK(settings.sensor_range_enabled);
    CHECK(settings.sensor_range_lo == -2.5);
    CHECK(settings.sensor_range_hi == 4.0);
    CHECK(settings.command_limit_enabled);
    CHECK(settings.command_limit == 0.75);
    CHECK(pide::check_gains_settings(settings).ok());
}

TEST_CASE("csv and report: one row per table node") {
    const Generated generated = generate_text(kPlant + "history_sums = exponential\n");
    const auto files = pide::gains::csv_files(generated);
    REQUIRE(files.size() == 5);
    const auto rows = [](const std::string& text) {
        return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    };
    CHECK(files[0].first == "J1.csv");
    CHECK(files[0].second.rfind("y,value\n0,", 0) == 0);
    CHECK(rows(files[0].second) == generated.tables.j1.size() + 1);
    CHECK(files[1].first == "G1.csv");
    CHECK(files[1].second.rfind("lag,value\n", 0) == 0);
    CHECK(rows(files[1].second) == generated.tables.g1.size() + 1);
    CHECK(contains(files[1].second, "\n0.73,"));  // the end node of the outlet delay
    CHECK(files[2].first == "J0.csv");
    CHECK(rows(files[2].second) == generated.tables.j0.size() + 1);
    CHECK(contains(files[2].second, "\n0.5,"));
    CHECK(files[3].first == "K.csv");
    CHECK(rows(files[3].second) == 1 + 41 * 42 / 2);
    CHECK(files[4].first == "J.csv");
    CHECK(rows(files[4].second) == 1 + 41 * 41);
    const std::string report = pide::gains::report_json(generated);
    CHECK(contains(report, "\"grid\": 20,"));
    const std::size_t history_words = generated.history.outlet.size() + generated.history.input.size();
    CHECK(history_words > 0);  // history_sums = exponential
    CHECK(contains(report,
                   "\"table_sizes\": {\"j1\": 21, \"g1\": 16, \"j0\": 11, \"spatial_correction\": 20, "
                   "\"outlet_correction\": 17, \"k_y\": 0, \"k_u\": 0, \"outlet_history_sums\": " +
                       std::to_string(generated.history.outlet.size()) + ", \"input_history_sums\": " +
                       std::to_string(generated.history.input.size()) + ", \"jump_correction\": " +
                       std::to_string(pide::gains::law_shape(generated.config).jump_correction_length()) + "},"));
    CHECK(contains(
        report, "\"taps_per_step\": " + std::to_string(pide::gains::law_shape(generated.config).tap_count()) + "\n"));
    CHECK(contains(report, "\"table_bytes\": " + std::to_string(340 + 4 * history_words) +
                               ","));  // 4 * (21 + 16 + 11 + 20 + 17) + history
    CHECK(contains(report, "\"max_table_bytes\": 262144,"));
    CHECK(pide::gains::json_string("a\"b\\c\n") == "\"a\\\"b\\\\c\\u000a\"");
}

TEST_CASE("generate: non-finite kernels and unreachable tolerances are numerical errors") {
    const std::string explode =
        "c = sin(pi * x)\nf = exp(700 * y)\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\ngrid = 20\n";
    CHECK_THROWS_AS(generate_text(explode), pide::gains::NumericalError);
    const std::string strict =
        "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\n"
        "tolerance = 1e-13\nmax_grid = 80\n";
    std::string message;
    try {
        (void)generate_text(strict);
    } catch (const pide::gains::NumericalError& error) {
        message = error.what();
    }
    CHECK(contains(message,
                   "numerical failure: the automatic grid cannot reach relative error 1e-13 within max_grid = 80"));
}

TEST_CASE("generate: float overflow of a kernel value is a numerical error") {
    const std::string large = "c = 1e39 * sin(pi * x)\nf = 0\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\ngrid = 8\n";
    std::string message;
    try {
        (void)generate_text(large);
    } catch (const pide::gains::NumericalError& error) {
        message = error.what();
    }
    CHECK(contains(message, "overflows scalar = float"));
    CHECK_NOTHROW((void)generate_text(large + "scalar = double\n"));
}

TEST_CASE("generate: a plant given by tables has the kernels of the same plant given by formulas") {
    const std::string data = PIDE_GAINS_TEST_DATA_DIR;
    const Generated tables = pide::gains::generate(pide::gains::load_config(data + "/tables.conf"));
    const Generated formulas = generate_text(
        "c = x * (1 - x)\nf = (1 + x) * (2 - y)\nD1 = 1\nD2 = 1\nperiod = 0.1\nsensors = 11\ngrid = 20\n");
    REQUIRE(tables.tables.j1.size() == formulas.tables.j1.size());
    for (std::size_t i = 0; i < tables.tables.j1.size(); ++i)
        CHECK(tables.tables.j1[i] == doctest::Approx(formulas.tables.j1[i]).epsilon(1e-10));
    for (std::size_t m = 0; m < tables.tables.g1.size(); ++m)
        CHECK(tables.tables.g1[m] == doctest::Approx(formulas.tables.g1[m]).epsilon(1e-10));
    for (std::size_t m = 0; m < tables.tables.j0.size(); ++m)
        CHECK(tables.tables.j0[m] == doctest::Approx(formulas.tables.j0[m]).epsilon(1e-10));
    CHECK(pide::gains::header_text(tables) != pide::gains::header_text(formulas));  // different digests
}

TEST_CASE("report: the plant and the law's settings as configured") {
    const std::string report = pide::gains::report_json(generate_text(kPlant + "output_filter_tau = 0.02\n"));
    const pide::gains::Config config = pide::gains::parse_config(kPlant, "p.conf");
    const std::string plant = "\"plant\": {\"c\": {\"expression\": \"" + config.c_text +
                              "\"}, \"f\": {\"expression\": \"" + config.f_text +
                              "\"}, \"D1_s\": " + pide::gains::shortest_decimal(config.input_delay_s) +
                              ", \"D2_s\": " + pide::gains::shortest_decimal(config.state_delay_s) + "},";
    CAPTURE(report);
    CHECK(contains(report, plant));
    CHECK(contains(report, "\"law\": {\"period_s\": " + pide::gains::shortest_decimal(config.period_s) +
                               ", \"sensors\": " + std::to_string(config.sensor_count) + ", \"finite_time_s\": " +
                               pide::gains::shortest_decimal(1.0 + config.input_delay_s + config.state_delay_s)));
    CHECK(contains(report, "\"quadrature\": \"simpson_alt\", \"scalar\": \"float\""));
    CHECK(contains(report, "\"output_filter_tau_s\": 0.02}"));
}
