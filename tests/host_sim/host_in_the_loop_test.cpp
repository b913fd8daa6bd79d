// Host-in-the-loop: the plant simulator closed with pide::Controller<Gains>, the
// constexpr tables of headers generated at build time by pide_generate_gains.
#include "loop_support.hpp"
#include "pide/sim/run.hpp"

#include "paper_case_i_gains.hpp"
#include "paper_case_ii_gains.hpp"
#include "sim_case_i_t010_gains.hpp"
#include "sim_case_ii_t010_gains.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace pide::sim;
using namespace pide::sim::test;

namespace {

struct FiniteTimeResidual {
    double after_t_f;  ///< ||u|| one period after t_F, relative to the peak
    double at_30;      ///< ||u|| at t = 30, relative to the peak
};

template <class Gains>
FiniteTimeResidual finite_time_residual(const pide::gains::Config& config) {
    RunSettings settings;
    settings.t_end_s = 30.0;
    settings.field_times = 2;
    const RunResult result = run_generated<Gains>(config, settings);
    const FiniteTimeResidual residual{norm_at(result, result.finite_time_s + Gains::period_s) / result.peak_norm,
                                      norm_at(result, 30.0) / result.peak_norm};
    MESSAGE(config.source_path << " (plant grid " << result.plant_grid << "): ||u||/peak one period after t_F = "
                               << residual.after_t_f << ", at t = 30: " << residual.at_30);
    return residual;
}

}  // namespace

TEST_CASE("sim: host-in-the-loop, period 0.01 and 101 sensors, case (i): finite-time convergence") {
    const FiniteTimeResidual r = finite_time_residual<pide_test_case_i_t010::Gains>(test_config("case_i_t010.conf"));
    CHECK(r.after_t_f <= 1e-2);
    CHECK(r.at_30 <= 1e-6);
}

TEST_CASE("sim: host-in-the-loop, period 0.01 and 101 sensors, case (ii): finite-time convergence") {
    const FiniteTimeResidual r =
        finite_time_residual<pide_test_case_ii_t010::Gains>(test_config("case_ii_t010.conf"));
    CHECK(r.after_t_f <= 1e-2);
    CHECK(r.at_30 <= 1e-6);
}

TEST_CASE("sim: host-in-the-loop at the paper's period 0.001 (reconstruction), case (i)") {
    static_assert(pide_case_i::Gains::reconstruction_factor == 10);
    static_assert(pide_case_i::Gains::source_correction);
    const FiniteTimeResidual r = finite_time_residual<pide_case_i::Gains>(paper_config("paper_case_i.conf"));
    CHECK(r.after_t_f <= 2e-4);  // 1.8e-5 measured with the source-term correction (5.5e-3 without)
    CHECK(r.at_30 <= 1e-6);
}

TEST_CASE("sim: host-in-the-loop at the paper's period 0.001 (reconstruction), case (ii)") {
    static_assert(pide_case_ii::Gains::reconstruction_factor == 10);
    static_assert(pide_case_ii::Gains::source_correction);
    const FiniteTimeResidual r = finite_time_residual<pide_case_ii::Gains>(paper_config("paper_case_ii.conf"));
    CHECK(r.after_t_f <= 5e-4);  // 7.8e-5 measured with the source-term correction (2.7e-2 without)
    CHECK(r.at_30 <= 1e-6);
}

TEST_CASE("sim: the generated-header controller and the run-time controller close the same loop") {
    const pide::gains::Config config = test_config("case_ii_t010.conf");
    RunSettings settings;
    settings.t_end_s = 8.0;
    settings.field_times = 2;
    const RunResult generated = run_generated<pide_test_case_ii_t010::Gains>(config, settings);
    const RunResult runtime = run(config, Scenario::compensated, settings);
    REQUIRE(generated.trace.size() == runtime.trace.size());
    double largest = 0.0, difference = 0.0;
    for (std::size_t k = 0; k < generated.trace.size(); ++k) {
        largest = std::max(largest, std::fabs(runtime.trace[k].input));
        difference = std::max(difference, std::fabs(generated.trace[k].input - runtime.trace[k].input));
    }
    CHECK(largest > 0.1);
    CHECK(difference <= 1e-5 * largest);
}
