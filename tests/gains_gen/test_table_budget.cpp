// max_table_bytes: the predicted table bytes against the literals of generated
// headers (counted in the header text, not taken from the generator's vectors),
// the budget check and its messages.
#include "pide/gains/table_budget.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "pide/gains/generate.hpp"
#include "pide/gains/header_writer.hpp"

namespace {

using pide::gains::Config;
using pide::gains::ConfigError;
using pide::gains::parse_config;

const std::string kKernels = "c = sin(pi * x)\nf = exp(x + y^2)\ngrid = 20\n";

/// Literals of the namespace-level table `name` (between "> name = {" and "};").
std::size_t literal_count(const std::string& header, const std::string& name) {
    const std::string opening = "> " + name + " = {";
    const std::size_t start = header.find(opening);
    REQUIRE(start != std::string::npos);
    const std::size_t end = header.find("};", start);
    REQUIRE(end != std::string::npos);
    std::size_t commas = 0;
    for (std::size_t i = start + opening.size(); i < end; ++i) commas += header[i] == ',' ? 1 : 0;
    return commas;  // every literal is followed by a comma
}

/// Bytes of one literal, from the header's `using Scalar = ...;`.
std::size_t scalar_bytes(const std::string& header) {
    if (header.find("\nusing Scalar = float;\n") != std::string::npos) return 4;
    REQUIRE(header.find("\nusing Scalar = double;\n") != std::string::npos);
    return 8;
}

std::string budget_error(const Config& config) {
    try {
        pide::gains::check_table_budget(config);
    } catch (const ConfigError& error) {
        return error.what();
    }
    FAIL("no ConfigError from check_table_budget");
    return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("table budget: the predicted bytes are the bytes of the generated header's tables") {
    const std::vector<std::string> plants{
        // reconstruction R = 2, D2 not a multiple of T, source correction on
        "D1 = 0.5\nD2 = 0.73\nperiod = 0.05\nsensors = 11\n",
        "D1 = 0.5\nD2 = 0.73\nperiod = 0.05\nsensors = 11\nsource_correction = off\n",
        // point sensors, double, trapezoid, both delays off the period grid
        "D1 = 0.9\nD2 = 0.4\nperiod = 0.03\nsensors = 7\nreconstruction = off\nscalar = double\n"
        "quadrature = trapezoid\n",
        // dy/T = 11.1: R = 12, fractional node lags (two-row interpolation), classic Simpson
        "D1 = 0.37\nD2 = 0.61\nperiod = 0.003\nsensors = 31\nquadrature = simpson\n",
        "D1 = 0.37\nD2 = 0.61\nperiod = 0.003\nsensors = 31\nscalar = double\n",
        // the paper's sampling: T = dy (R = 1) and T = dy/10 (R = 10)
        "D1 = 1\nD2 = 2\nperiod = 0.01\nsensors = 101\n",
        "D1 = 2\nD2 = 1\nperiod = 0.001\nsensors = 101\n",
    };
    for (const std::string& plant : plants) {
        CAPTURE(plant);
        const Config config = parse_config(kKernels + plant, "p.conf");
        const auto predicted = pide::gains::table_sizes(config);
        REQUIRE(predicted.has_value());
        const std::string header = pide::gains::header_text(pide::gains::generate(config));
        CHECK(predicted->lengths[pide::GainsTable::j1] == literal_count(header, "j1"));
        CHECK(predicted->lengths[pide::GainsTable::g1] == literal_count(header, "g1"));
        CHECK(predicted->lengths[pide::GainsTable::j0] == literal_count(header, "j0"));
        CHECK(predicted->lengths[pide::GainsTable::spatial_correction] == literal_count(header, "spatial_correction"));
        CHECK(predicted->lengths[pide::GainsTable::outlet_correction] == literal_count(header, "outlet_correction"));
        CHECK(predicted->lengths[pide::GainsTable::jump_correction] == literal_count(header, "jump_correction"));
        std::size_t bytes = 0;
        for (const char* table : {"j1", "g1", "j0", "spatial_correction", "outlet_correction", "jump_correction"})
            bytes += literal_count(header, table) * scalar_bytes(header);
        CHECK(predicted->bytes() == bytes);
        CHECK_NOTHROW(pide::gains::check_table_budget(config));
    }
}

TEST_CASE("table budget: the paper's configurations against the default 256 KiB") {
    const std::string configs = PIDE_GAINS_PAPER_CONFIG_DIR;
    const Config case_i = pide::gains::load_config(configs + "/paper_case_i.conf");
    const Config case_ii = pide::gains::load_config(configs + "/paper_case_ii.conf");
    CHECK(case_i.max_table_bytes == 262144);
    CHECK(pide::gains::table_sizes(case_i)->bytes() == 4 * (1001 + 2001 + 1001 + 1000 + 2010 + 10));   // 28092
    CHECK(pide::gains::table_sizes(case_ii)->bytes() == 4 * (1001 + 1001 + 2001 + 1000 + 1010 + 10));  // 24092
    CHECK_NOTHROW(pide::gains::check_table_budget(case_i));
    CHECK_NOTHROW(pide::gains::check_table_budget(case_ii));
}

TEST_CASE("table budget: over budget is a configuration error naming the sizes, keys and budget") {
    const std::string plant = kKernels + "D1 = 1\nD2 = 2\nperiod = 1e-6\nsensors = 101\n";
    CHECK(budget_error(parse_config(plant, "p.conf")) ==
          "p.conf:6: key 'period': value '1e-6': the gain tables would take 28080012 bytes (7020003 float values: "
          "j1 1000001, g1 2000001, j0 1000001, spatial_correction 1000000, outlet_correction 2010000, "
          "jump_correction 10000), more than "
          "the default max_table_bytes = 262144; their lengths follow from period, sensors = 101 (line 7), "
          "D1 = 1 (line 4), D2 = 2 (line 5): use a longer period, fewer sensors or shorter delays, or raise "
          "max_table_bytes");
    const std::string raised = budget_error(parse_config(plant + "max_table_bytes = 28080011\n", "p.conf"));
    CHECK(contains(raised, "more than max_table_bytes = 28080011 (line 8);"));
    CHECK_NOTHROW(pide::gains::check_table_budget(parse_config(plant + "max_table_bytes = 28080012\n", "p.conf")));
}

TEST_CASE("table budget: many point sensors are blamed on 'sensors', long delays on 'period'") {
    const std::string sensors =
        budget_error(parse_config(kKernels + "D1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 100000\n", "p.conf"));
    CHECK(contains(sensors, "p.conf:7: key 'sensors': value '100000': the gain tables would take 400128 bytes"));
    CHECK(contains(sensors, "follow from sensors, period = 0.1 (line 6), D1 = 1 (line 4), D2 = 2 (line 5)"));
    const std::string delays =
        budget_error(parse_config(kKernels + "D1 = 20000\nD2 = 40000\nperiod = 0.1\nsensors = 11\n", "p.conf"));
    // j1 11 + g1 400001 + j0 200001, and hold_midpoint's corrections (T = dy, D1/T and D2/T whole):
    // spatial 10 + outlet 400001 + jump 1 floats.
    CHECK(contains(delays, "p.conf:6: key 'period': value '0.1': the gain tables would take 4000100 bytes"));
}

TEST_CASE("table budget: periods too small to count are refused without counting") {
    const Config countable = parse_config(kKernels + "D1 = 1\nD2 = 2\nperiod = 1e-12\nsensors = 101\n", "p.conf");
    REQUIRE(pide::gains::table_sizes(countable).has_value());  // about 7e12 values, still counted
    CHECK(pide::gains::table_sizes(countable)->entries() > 7000000000000);
    CHECK(contains(budget_error(countable), "p.conf:6: key 'period': value '1e-12': the gain tables would take "));
    for (const std::string period : {"1e-16", "1e-300", "5e-324"}) {
        CAPTURE(period);
        const Config config =
            parse_config(kKernels + "D1 = 1\nD2 = 2\nperiod = " + period + "\nsensors = 101\n", "p.conf");
        CHECK_FALSE(pide::gains::table_sizes(config).has_value());
        CHECK(contains(budget_error(config), "p.conf:6: key 'period': value '" + period +
                                                 "': the gain tables would need more than 1e+15 float values, far "
                                                 "more than the default max_table_bytes = 262144"));
    }
}

TEST_CASE("table budget: the key does not change the header") {
    const std::string plant = kKernels + "D1 = 0.5\nD2 = 0.73\nperiod = 0.05\nsensors = 11\n";
    const Config plain = parse_config(plant, "p.conf");
    const Config budgeted = parse_config(plant + "max_table_bytes = 1000\n", "p.conf");
    CHECK(budgeted.max_table_bytes == 1000);
    CHECK(pide::gains::header_text(pide::gains::generate(plain)) ==
          pide::gains::header_text(pide::gains::generate(budgeted)));
}
