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
#include <iomanip>

using namespace pide::sim;
using namespace pide::sim::test;

namespace {

struct FiniteTimeResidual {
    double after_t_f;  ///< ||u|| one period after t_F, relative to the peak
    double at_end;     ///< ||u|| at t_end, relative to the peak
    std::size_t plant_grid;
};

template <class Gains>
FiniteTimeResidual finite_time_residual(const pide::gains::Config& config, RunSettings settings) {
    settings.field_times = 2;
    const RunResult result = run_generated<Gains>(config, settings);
    const FiniteTimeResidual residual{norm_at(result, result.finite_time_s + Gains::period_s) / result.peak_norm,
                                      norm_at(result, settings.t_end_s) / result.peak_norm, result.plant_grid};
    MESSAGE(config.source_path << " (plant grid " << result.plant_grid << ", true D1 " << std::setprecision(9)
                               << settings.d1_true_s.value_or(config.input_delay_s)
                               << "): ||u||/peak one period after t_F = " << residual.after_t_f
                               << ", at t = " << settings.t_end_s << ": " << residual.at_end);
    return residual;
}

template <class Gains>
FiniteTimeResidual finite_time_residual(const pide::gains::Config& config, double t_end_s) {
    RunSettings settings;
    settings.t_end_s = t_end_s;
    return finite_time_residual<Gains>(config, settings);
}

// One period after t_F = 4 of the paper's cases: the residual, not the decay after it.
constexpr double kJustAfterTf = 4.01;

}  // namespace

TEST_CASE("sim: host-in-the-loop, period 0.01 and 101 sensors, case (i): finite-time convergence") {
    const FiniteTimeResidual r =
        finite_time_residual<pide_test_case_i_t010::Gains>(test_config("case_i_t010.conf"), 30.0);
    CHECK(r.after_t_f <= 1e-2);
    CHECK(r.at_end <= 1e-6);
}

TEST_CASE("sim: host-in-the-loop, period 0.01 and 101 sensors, case (ii): finite-time convergence") {
    const FiniteTimeResidual r =
        finite_time_residual<pide_test_case_ii_t010::Gains>(test_config("case_ii_t010.conf"), 30.0);
    CHECK(r.after_t_f <= 1e-2);
    CHECK(r.at_end <= 1e-6);
}

// Bounds from the plant-refinement study (the next test; docs/numerics.md section 6):
// converged residuals 1.35e-4 (i) and 1.02e-4 (ii) with hold_midpoint, the default grid 4000
// within 6% and 2%.
TEST_CASE("sim: host-in-the-loop at the paper's period 0.001 (reconstruction), case (i)") {
    static_assert(pide_case_i::Gains::reconstruction_factor == 10);
    static_assert(pide_case_i::Gains::source_correction && pide_case_i::Gains::hold_midpoint);
    const FiniteTimeResidual r =
        finite_time_residual<pide_case_i::Gains>(paper_config("paper_case_i.conf"), kJustAfterTf);
    CHECK(r.plant_grid == 4000);
    CHECK(r.after_t_f >= 1.2e-4);  // 1.42e-4 measured (4.25e-4 without hold_midpoint)
    CHECK(r.after_t_f <= 1.7e-4);
}

TEST_CASE("sim: host-in-the-loop at the paper's period 0.001 (reconstruction), case (ii)") {
    static_assert(pide_case_ii::Gains::reconstruction_factor == 10);
    static_assert(pide_case_ii::Gains::source_correction && pide_case_ii::Gains::hold_midpoint);
    const FiniteTimeResidual r =
        finite_time_residual<pide_case_ii::Gains>(paper_config("paper_case_ii.conf"), kJustAfterTf);
    CHECK(r.plant_grid == 4000);
    CHECK(r.after_t_f >= 0.85e-4);  // 1.03e-4 measured (2.48e-4 without hold_midpoint)
    CHECK(r.after_t_f <= 1.25e-4);
}

TEST_CASE("sim: host-in-the-loop at the paper's period 0.001 decays after t_F, both cases (plant grid 1000)") {
    RunSettings settings;
    settings.t_end_s = 12.0;  // 3 t_F
    settings.plant_grid = 1000;
    CHECK(finite_time_residual<pide_case_i::Gains>(paper_config("paper_case_i.conf"), settings).at_end <= 1e-6);
    CHECK(finite_time_residual<pide_case_ii::Gains>(paper_config("paper_case_ii.conf"), settings).at_end <= 2e-6);
}

TEST_CASE("sim: host-in-the-loop residual at the paper's period converges as the plant grid is refined") {
    const pide::gains::Config config = paper_config("paper_case_i.conf");
    double residual[4];
    const std::size_t grids[4] = {1000, 2000, 4000, 8000};
    for (int k = 0; k < 4; ++k) {
        RunSettings settings;
        settings.t_end_s = kJustAfterTf;
        settings.plant_grid = grids[k];
        residual[k] = finite_time_residual<pide_case_i::Gains>(config, settings).after_t_f;
    }
    const double first_change = std::fabs(residual[1] - residual[2]);   // 2.1e-5
    const double second_change = std::fabs(residual[2] - residual[3]);  // 5.9e-6: second order
    MESSAGE("changes between successive grids: " << std::fabs(residual[0] - residual[1]) << ", " << first_change << ", "
                                                 << second_change);
    CHECK(second_change < 0.5 * first_change);
    CHECK(second_change < 0.05 * residual[3]);
    // No cancellation at one plant step per period (N = 1000): not below the refined residual.
    CHECK(residual[0] >= residual[3]);
}

TEST_CASE("sim: host-in-the-loop with a true input delay just off the design value, case (i)") {
    // At D1 = 1 the input's steps reach the sensors exactly at the sampling instants (a tie,
    // read as the newer value, input_line.hpp); 1e-7 longer they arrive just after, and each
    // sensor reads the older value; 1e-7 shorter is the tie's side.
    const pide::gains::Config config = paper_config("paper_case_i.conf");
    RunSettings settings;
    settings.t_end_s = kJustAfterTf;
    settings.plant_grid = 2000;  // off the grid the jumps fall between nodes; still within 2% here
    const double design = finite_time_residual<pide_case_i::Gains>(config, settings).after_t_f;
    settings.d1_true_s = 1.0 + 1e-7;
    const double longer = finite_time_residual<pide_case_i::Gains>(config, settings).after_t_f;
    settings.d1_true_s = 1.0 - 1e-7;
    const double shorter = finite_time_residual<pide_case_i::Gains>(config, settings).after_t_f;
    // hold_midpoint reads the tie as the mean of both sides; off the tie it subtracts a half jump
    // the samples did not see: 1.56e-3 measured (1.21e-3 without hold_midpoint).
    CHECK(longer >= 1.0e-3);
    CHECK(longer <= 2.0e-3);
    CHECK(shorter == doctest::Approx(design).epsilon(0.01));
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
