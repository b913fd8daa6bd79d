// verify(): accepts the stable designs and rejects the two failure modes of
// docs/numerics.md sections 4 and 5 (on the coarser period 0.01 to keep the run
// short); the horizon, the window timing, the history energy, a loop that
// reaches zero and the inconclusive verdict.
#include "loop_support.hpp"
#include "pide/sim/verify.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

using namespace pide::sim;
using namespace pide::sim::test;

namespace {

VerifyResult verify_config(const pide::gains::Config& config, const VerifySettings& settings = {}) {
    const VerifyResult result = verify(config, settings);
    MESSAGE(config.source_path << ": growth per unit time " << result.growth_per_unit_time << " over "
                               << result.simulated_s << " time units, plant grid " << result.plant_grid << ", "
                               << verdict_name(result.verdict) << ": " << result.reason);
    return result;
}

VerifyResult verify_config(const std::string& name) { return verify_config(test_config(name)); }

// The paper's period 0.001 on plant grid 1000 (a quarter of the default 4000, whose
// residual study, test_host_in_the_loop.cpp, shows it within 10% there) and the
// minimum horizon, 8 windows of 5 (shorter windows leave the estimate unconverged).
VerifySettings paper_period_settings() {
    VerifySettings settings;
    settings.horizon_s = 40.0;
    settings.plant_grid = 1000;
    return settings;
}

}  // namespace

TEST_CASE("sim: verify accepts the default design (alternative extended Simpson), both cases") {
    for (const char* name : {"case_i_t010.conf", "case_ii_t010.conf"}) {
        const VerifyResult result = verify_config(name);
        CHECK(result.verdict == Verdict::accepted);
        CHECK(result.accepted);
        CHECK(result.growth_per_unit_time < 0.8);
    }
}

TEST_CASE("sim: verify rejects case (ii) with the classic composite Simpson rule") {
    const VerifyResult result = verify_config("case_ii_simpson_t010.conf");
    CHECK(result.verdict == Verdict::rejected);
    CHECK(result.growth_per_unit_time > 1.5);
    // The power iteration has converged: the last windows agree with each other and with the estimate.
    REQUIRE(result.window_growth.size() >= 6);
    const std::size_t n = result.window_growth.size();
    CHECK(result.window_growth[n - 1] == doctest::Approx(result.window_growth[n - 2]).epsilon(0.02));
    CHECK(result.growth_per_unit_time == doctest::Approx(result.window_growth[n - 1]).epsilon(0.02));
}

TEST_CASE("sim: verify rejects point sensors sampled faster than their spacing, accepts the reconstruction") {
    for (const char* name : {"case_i_points_m51.conf", "case_ii_points_m51.conf"}) {
        const VerifyResult result = verify_config(name);
        CHECK(result.verdict == Verdict::rejected);
        CHECK(result.growth_per_unit_time > 1.3);
    }
    const VerifyResult cured = verify_config("case_ii_recon_m51.conf");
    CHECK(cured.verdict == Verdict::accepted);
}

TEST_CASE("sim: verify accepts the paper's configuration as shipped (period 0.001, reconstruction), case (ii)") {
    const VerifyResult result = verify_config(paper_config("paper_case_ii.conf"), paper_period_settings());
    CHECK(result.plant_grid == 1000);
    CHECK(result.verdict == Verdict::accepted);
    CHECK(result.growth_per_unit_time < 0.6);
}

TEST_CASE("sim: verify rejects, at the paper's period 0.001, case (ii) with Simpson and with point sensors") {
    for (const std::string name : {"paper_case_ii_simpson.conf", "paper_case_ii_points.conf"}) {
        const VerifyResult result = verify_config(test_config(name), paper_period_settings());
        CHECK(result.verdict == Verdict::rejected);
        CHECK(result.growth_per_unit_time > 1.5);
    }
}

TEST_CASE("sim: verify needs 3 t_F and 8 windows, and rejects a slowly growing loop that short runs accept") {
    const pide::gains::Config config = test_config("case_ii_points_t00903.conf");
    VerifySettings settings;
    CHECK(minimum_horizon_s(config, settings) == doctest::Approx(40.0));  // 8 windows of 5 > 3 t_F = 12
    settings.horizon_s = 10.01;
    CHECK_THROWS_AS(verify(config, settings), std::invalid_argument);
    const VerifyResult result = verify_config(config);
    CHECK(result.simulated_s >= 60.0);
    CHECK(result.verdict == Verdict::rejected);
    CHECK(result.growth_per_unit_time > 1.02);
    // The first windows still decay: a horizon of two windows would have accepted it.
    REQUIRE(result.window_growth.size() >= 2);
    CHECK(result.window_growth[1] < 0.99);
}

TEST_CASE("sim: verify is inconclusive when the last windows disagree beyond the tolerance") {
    VerifySettings settings;
    settings.tolerance = 1e-6;
    const VerifyResult result = verify_config(test_config("case_ii_points_t00903.conf"), settings);
    CHECK(result.verdict == Verdict::inconclusive);
    CHECK_FALSE(result.accepted);
    CHECK(result.reason.find("not converged") != std::string::npos);
}

TEST_CASE("sim: verify observes at whole periods and keeps the last window when T does not divide the horizon") {
    const pide::gains::Config config = test_config("case_i_t012.conf");
    VerifySettings settings;
    settings.horizon_s = 40.0;
    const VerifyResult result = verify_config(config, settings);
    CHECK(result.window_s == doctest::Approx(417 * 0.012).epsilon(1e-12));
    REQUIRE(result.window_growth.size() == 8);  // ceil(40 / 5.004): the last window is run to its end
    CHECK(result.simulated_s == doctest::Approx(8 * 417 * 0.012).epsilon(1e-12));
    CHECK(result.verdict == Verdict::accepted);
    // The long-run growth (0.566 over 200 time units) within 2%.
    CHECK(result.growth_per_unit_time == doctest::Approx(0.566).epsilon(0.02));
}

TEST_CASE("sim: verify accepts a loop that reaches exactly zero") {
    const VerifyResult result = verify_config("zero_loop.conf");
    CHECK(result.verdict == Verdict::accepted);
    CHECK(result.growth_per_unit_time == 0.0);
    CHECK(result.simulated_s <= 5.0 + 1e-9);
}
