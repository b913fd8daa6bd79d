// A fixed grid from the documented minimum, grid = 4, upwards: the header is
// generated, and its error estimate is finite and at least about the true
// error (against grid 320).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cli_run.hpp"
#include "pide/gains/config.hpp"
#include "pide/gains/generate.hpp"

namespace {

using pide::gains::Generated;

const std::string kZero = "c = 0\nf = 0\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\n";
const std::string kPaper = "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\n";
const std::string kOddDelays =
    "c = sin(pi * x)\nf = (1 + x) * (2 - y)\nD1 = 0.37\nD2 = 0.73\nperiod = 0.01\nsensors = 11\n";

Generated generate_text(const std::string& text) {
    return pide::gains::generate(pide::gains::parse_config(text, "grid.conf"));
}

/// max |a - b| over the three kernel tables, relative to max |b|.
double relative_difference(const Generated& a, const Generated& b) {
    double difference = 0.0, scale = 0.0;
    for (const pide::GainsTable table : {pide::GainsTable::j1, pide::GainsTable::g1, pide::GainsTable::j0}) {
        const auto& x = a.table(table);
        const auto& y = b.table(table);
        REQUIRE(x.size() == y.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
            difference = std::max(difference, std::fabs(x[i] - y[i]));
            scale = std::max(scale, std::fabs(y[i]));
        }
    }
    return difference / scale;
}

}  // namespace

TEST_CASE("fixed grid: grid = 4 .. 9 generates a header for f = 0") {
    for (std::size_t grid = 4; grid <= 9; ++grid) {
        CAPTURE(grid);
        const Generated generated = generate_text(kZero + "grid = " + std::to_string(grid) + "\n");
        CHECK(generated.solve.grid == grid);
        CHECK(generated.solve.error_estimate == 0.0);
        CHECK(generated.solve.reached_tolerance);
    }
}

TEST_CASE("fixed grid: grid = 4 .. 9 has a finite estimate that bounds the true error") {
    for (const std::string& plant : {kPaper, kOddDelays}) {
        const Generated reference = generate_text(plant + "grid = 320\n");
        for (std::size_t grid = 4; grid <= 9; ++grid) {
            CAPTURE(plant);
            CAPTURE(grid);
            const Generated generated = generate_text(plant + "grid = " + std::to_string(grid) + "\n");
            CHECK(generated.solve.grid == grid);
            const double estimate = generated.solve.error_estimate;
            const double error = relative_difference(generated, reference);
            CAPTURE(estimate);
            CAPTURE(error);
            CHECK(std::isfinite(estimate));
            CHECK(estimate >= 0.5 * error);
            CHECK(estimate <= 20.0 * error);  // conservative: narrow pieces widen it (solve_auto.cpp)
        }
    }
}

TEST_CASE("fixed grid: gains_gen writes a header with grid = 4") {
    pide_test::Scratch scratch("pide_gains_grid4");
    pide_test::write_bytes(scratch / "g.conf", kZero + "grid = 4\n");
    const pide_test::CliRun run =
        pide_test::run_gains_gen({"--config", scratch / "g.conf", "--out", scratch / "g.hpp"});
    CHECK(run.exit_code == 0);
    CHECK(run.err.empty());
    CHECK(pide_test::contains(run.out, "(grid 4, relative error estimate 0,"));
    CHECK(pide_test::contains(pide_test::read_bytes(scratch.path / "g.hpp"), "struct Gains"));
}
