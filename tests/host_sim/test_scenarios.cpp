// The paper's comparisons through run() (tables solved at run time, the
// firmware's RuntimeController), against the reference figures of docs/numerics.md section 6.
#include "loop_support.hpp"
#include "pide/sim/run.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace pide::sim;
using namespace pide::sim::test;

namespace {

RunResult run_to(const pide::gains::Config& config, Scenario scenario, double t_end_s) {
    RunSettings settings;
    settings.t_end_s = t_end_s;
    settings.field_times = 2;
    return run(config, scenario, settings);
}

}  // namespace

TEST_CASE("sim: run(open) from a configuration file reproduces the open-loop figures") {
    const RunResult result = run_to(test_config("case_i_t010.conf"), Scenario::open, 12.0);
    CHECK(result.plant_grid == 400);
    CHECK(norm_at(result, 4.0) == doctest::Approx(0.76).epsilon(0.02));
    CHECK(norm_at(result, 12.0) == doctest::Approx(34.0).epsilon(0.02));
}

TEST_CASE("sim: nominal (delay-free) law diverges faster than the open loop, case (i)") {
    const RunResult result = run_to(test_config("case_i_t010.conf"), Scenario::nominal, 12.0);
    CHECK(norm_at(result, 4.0) == doctest::Approx(27.0).epsilon(0.05));
    CHECK(norm_at(result, 8.0) == doctest::Approx(2.3e3).epsilon(0.05));
    CHECK(norm_at(result, 12.0) == doctest::Approx(1.7e5).epsilon(0.05));
}

TEST_CASE("sim: nominal (delay-free) law diverges faster than the open loop, case (ii)") {
    const RunResult result = run_to(test_config("case_ii_t010.conf"), Scenario::nominal, 12.0);
    CHECK(norm_at(result, 4.0) == doctest::Approx(1.9).epsilon(0.05));
    CHECK(norm_at(result, 8.0) == doctest::Approx(43.0).epsilon(0.05));
    CHECK(norm_at(result, 12.0) == doctest::Approx(590.0).epsilon(0.05));
}

TEST_CASE("sim: compensated loop does not grow after t_F, both cases") {
    for (const std::string name : {"case_i_t010.conf", "case_ii_t010.conf"}) {
        CAPTURE(name);
        const RunResult result = run_to(test_config(name), Scenario::compensated, 20.0);
        const double t_f = result.finite_time_s;
        const double at_t_f = norm_at(result, t_f + 0.01);
        CHECK(at_t_f < 1e-2 * result.peak_norm);
        // The residual of sampling may swell briefly before it decays; it never grows past a few times its value.
        CHECK(max_norm_from(result, t_f + 0.01) <= 3.0 * at_t_f);
        CHECK(max_norm_from(result, 15.0) < 0.1 * at_t_f);
    }
}

TEST_CASE("sim: case (i) with both delays under- or over-estimated by 0.1 stays stable (slow decay)") {
    for (const double offset : {-0.1, 0.1}) {
        CAPTURE(offset);
        RunSettings settings;
        settings.t_end_s = 30.0;
        settings.field_times = 2;
        settings.d1_true_s = 1.0 + offset;
        settings.d2_true_s = 2.0 + offset;
        const RunResult result = run(test_config("case_i_t010.conf"), Scenario::compensated, settings);
        // docs/numerics.md section 6: about 0.2, 0.022, 0.003, 3e-4 at t = 4, 10, 20, 30.
        const double expected[][2] = {{4.0, 0.2}, {10.0, 0.022}, {20.0, 0.003}, {30.0, 3e-4}};
        for (const auto& [t, norm] : expected) {
            CAPTURE(t);
            CHECK(norm_at(result, t) > 0.5 * norm);
            CHECK(norm_at(result, t) < 2.0 * norm);
        }
    }
}

TEST_CASE("sim: the residual after t_F falls when period and sensor spacing are refined together") {
    for (const std::string name : {"case_i", "case_ii"}) {
        CAPTURE(name);
        double residual[3];
        const char* levels[] = {"_t040.conf", "_t020.conf", "_t010.conf"};
        for (int level = 0; level < 3; ++level) {
            const pide::gains::Config config = test_config(name + levels[level]);
            const RunResult result = run_to(config, Scenario::compensated, 5.0);
            residual[level] = norm_at(result, result.finite_time_s + config.period_s) / result.peak_norm;
        }
        MESSAGE(name << " residual after t_F at T = 0.04, 0.02, 0.01: " << residual[0] << ", " << residual[1] << ", "
                     << residual[2]);
        CHECK(residual[1] < 0.7 * residual[0]);
        CHECK(residual[2] < 0.7 * residual[1]);
        const double observed_order = std::log2(residual[0] / residual[2]) / 2.0;
        MESSAGE("observed order " << observed_order);
        CHECK(observed_order > 0.8);
    }
}

TEST_CASE("sim: run() refuses a configuration over its table budget in every scenario, before the run settings") {
    const pide::gains::Config config = test_config("over_budget.conf");
    for (const Scenario scenario : {Scenario::open, Scenario::nominal, Scenario::compensated}) {
        CAPTURE(scenario_names(scenario).word);
        try {
            run_to(config, scenario, 12.0);
            FAIL("no error");
        } catch (const pide::gains::ConfigError& e) {
            CHECK(std::string(e.what()).find("max_table_bytes") != std::string::npos);
        }
    }
}
