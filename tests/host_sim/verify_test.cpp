// verify(): accepts the stable designs and rejects the two failure modes of
// docs/numerics.md sections 4 and 5 (on the coarser period 0.01 to keep the run short).
#include "loop_support.hpp"
#include "pide/sim/verify.hpp"

#include <doctest/doctest.h>

using namespace pide::sim;
using namespace pide::sim::test;

namespace {

VerifyResult verify_config(const std::string& name) {
    const VerifyResult result = verify(test_config(name), VerifySettings{});
    MESSAGE(name << ": growth per unit time " << result.growth_per_unit_time << " over " << result.simulated_s
                 << " time units, plant grid " << result.plant_grid);
    return result;
}

}  // namespace

TEST_CASE("sim: verify accepts the default design (alternative extended Simpson), both cases") {
    for (const char* name : {"case_i_t010.conf", "case_ii_t010.conf"}) {
        const VerifyResult result = verify_config(name);
        CHECK(result.accepted);
        CHECK(result.growth_per_unit_time < 0.8);
    }
}

TEST_CASE("sim: verify rejects case (ii) with the classic composite Simpson rule") {
    const VerifyResult result = verify_config("case_ii_simpson_t010.conf");
    CHECK_FALSE(result.accepted);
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
        CHECK_FALSE(result.accepted);
        CHECK(result.growth_per_unit_time > 1.3);
    }
    const VerifyResult cured = verify_config("case_ii_recon_m51.conf");
    CHECK(cured.accepted);
}

TEST_CASE("sim: verify accepts the paper's configuration as shipped (period 0.001, reconstruction), case (ii)") {
    VerifySettings settings;
    settings.horizon_s = 20.0;
    settings.renormalise_every_s = 4.0;
    const VerifyResult result = verify(paper_config("paper_case_ii.conf"), settings);
    MESSAGE("paper_case_ii.conf: growth per unit time " << result.growth_per_unit_time);
    CHECK(result.plant_grid == 1000);
    CHECK(result.accepted);
}

TEST_CASE("sim: verify rejects, at the paper's period 0.001, case (ii) with Simpson and with point sensors") {
    VerifySettings settings;
    settings.horizon_s = 20.0;
    settings.renormalise_every_s = 4.0;
    for (const std::string name : {"paper_case_ii_simpson.conf", "paper_case_ii_points.conf"}) {
        const VerifyResult result = verify(test_config(name), settings);
        MESSAGE(name << ": growth per unit time " << result.growth_per_unit_time);
        CHECK_FALSE(result.accepted);
        CHECK(result.growth_per_unit_time > 1.5);
    }
}
