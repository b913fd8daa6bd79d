// The state law's error budget (law_budget.hpp): its double copy of the law is the
// controller's, and its exact terms show where the loop's order comes from: exact at
// the middle of the hold the loop is second order in T, exact at t_k it is first order.
#include "law_budget.hpp"
#include "loop_support.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace pide::sim::budget;
using pide::sim::test::test_config;

namespace {

pide::gains::Config config_at(const std::string& name, double period_s, std::size_t sensors, bool midpoint = true) {
    pide::gains::Config config = test_config(name);
    config.period_s = period_s;
    config.sensor_count = sensors;
    config.hold_midpoint = midpoint ? pide::gains::HoldMidpoint::on : pide::gains::HoldMidpoint::off;
    return config;
}

double m1(const pide::gains::Config& config, const Variant& v) {
    const BudgetRun run = run_budget(config, v);
    MESSAGE(config.source_path << " T = " << config.period_s << ", M = " << config.sensor_count << ", S "
                               << term_name(v.spatial) << ", O " << term_name(v.outlet) << ", I "
                               << term_name(v.input) << ": m1 = " << run.m1);
    return run.m1;
}

}  // namespace

TEST_CASE("law budget: the double copy of the law is the controller's, step by step") {
    struct Case {
        const char* name;
        double period_s;
        std::size_t sensors;
        bool midpoint;
    };
    for (const Case c : {Case{"plant_p4_t010.conf", 0.01, 101, true}, Case{"plant_p4_t010.conf", 0.005, 101, true},
                         Case{"plant_p4_t010.conf", 0.01, 101, false}}) {
        const BudgetRun run = run_budget(config_at(c.name, c.period_s, c.sensors, c.midpoint), {}, 8.0);
        CAPTURE(c.period_s);
        CAPTURE(c.midpoint);
        CHECK(run.copy_error <= 1e-12);
    }
}

TEST_CASE("law budget: exact terms at t_k + T/2 give a second-order loop, at t_k a first-order one") {
    const Variant mid{Term::exact_mid, Term::exact_mid, Term::exact_mid};
    const Variant now{Term::exact_now, Term::exact_now, Term::exact_now};
    const double mid_ratio =
        m1(config_at("case_i_t010.conf", 0.02, 51), mid) / m1(config_at("case_i_t010.conf", 0.01, 101), mid);
    const double now_ratio =
        m1(config_at("case_i_t010.conf", 0.02, 51), now) / m1(config_at("case_i_t010.conf", 0.01, 101), now);
    CHECK(mid_ratio >= 3.2);  // 3.5 measured
    CHECK(now_ratio >= 1.6);  // 2.0 measured
    CHECK(now_ratio <= 2.5);
}
