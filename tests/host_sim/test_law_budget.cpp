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
                               << term_name(v.spatial) << ", O " << term_name(v.outlet) << ", I " << term_name(v.input)
                               << std::string(v.past_held ? ", past read as held" : "")
                               << std::string(v.rule_input ? ", input on the rule" : "")
                               << std::string(v.no_window_ends ? ", windows' ends on means" : "")
                               << ": m1 = " << run.m1);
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
    CHECK(mid_ratio >= 3.2);  // 4.2 measured
    CHECK(now_ratio >= 1.6);  // 2.0 measured
    CHECK(now_ratio <= 2.5);
}

TEST_CASE("law budget: reverting any one part of the hold-midpoint law raises m1 at least twofold") {
    // T = 0.005: P4 with two fine nodes per sensor gap (M = 101) for the windows' ends, with one
    // sensor per period (M = 201) for the past and the input's cells; P5 for the input's cells.
    const pide::gains::Config recon = config_at("plant_p4_t010.conf", 0.005, 101);
    const pide::gains::Config point = config_at("plant_p4_t010.conf", 0.005, 201);
    const pide::gains::Config p5 = config_at("plant_p5_t010.conf", 0.005, 201);
    Variant past, rule, ends;
    past.past_held = true;
    rule.rule_input = true;
    ends.no_window_ends = true;
    CHECK(m1(recon, ends) >= 2.0 * m1(recon, {}));  // 2.2e-3 / 2.3e-4 measured
    CHECK(m1(point, past) >= 2.0 * m1(point, {}));  // 8.2e-4 / 2.3e-4
    CHECK(m1(p5, rule) >= 2.0 * m1(p5, {}));        // 1.3e-3 / 2.0e-4
}
