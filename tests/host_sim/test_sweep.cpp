// sweep(): the growth map over delay mismatches is the verify() estimate per point.
#include "loop_support.hpp"
#include "pide/sim/sweep.hpp"
#include "pide/sim/verify.hpp"

#include <doctest/doctest.h>

using namespace pide::sim;
using namespace pide::sim::test;

TEST_CASE("sim: sweep over d1 mismatch, case (i): stable around the design, slowest decay away from it") {
    const pide::gains::Config config = test_config("case_i_t010.conf");
    SweepSettings settings;
    settings.d1_offsets_s = {-0.1, 0.0, 0.1};
    settings.d2_offsets_s = {0.0, 0.1};
    settings.t_end_s = 40.0;
    const SweepResult result = sweep(config, settings);
    REQUIRE(result.points.size() == 6);
    CHECK(result.points[0].d1_offset_s == -0.1);
    CHECK(result.points[1].d2_offset_s == 0.1);
    CHECK(result.points[5].d1_offset_s == 0.1);
    for (const SweepPoint& point : result.points) {
        CAPTURE(point.d1_offset_s);
        CAPTURE(point.d2_offset_s);
        MESSAGE("d1 offset " << point.d1_offset_s << ", d2 offset " << point.d2_offset_s << ": growth "
                             << point.growth_per_unit_time);
        CHECK(point.period_s == config.period_s);
        CHECK(point.verdict == Verdict::accepted);
    }
    const double exact = result.points[2].growth_per_unit_time;
    CHECK(exact < result.points[0].growth_per_unit_time);
    CHECK(exact < result.points[4].growth_per_unit_time);

    VerifySettings direct;
    direct.horizon_s = 40.0;
    direct.d1_true_s = 1.1;
    direct.d2_true_s = 2.1;
    CHECK(verify(config, direct).growth_per_unit_time == doctest::Approx(result.points[5].growth_per_unit_time));
}
