// Outlet feedback through host_sim's run(): pide::RuntimeController with the filters of
// feedback = outlet configurations on the outlet sample alone, preloaded with the known
// past, and the reference observer beside the loop (trace e_norm).
//
// The FIR law against an explicit-observer law: the second loop applies the state-feedback
// law (its own tables, 101 sensors at T = 0.01, from a state-feedback configuration of the
// same plant) to the reference observer's estimate uh (uh at the sensor positions, the
// measured y as the outlet sample and its history). Both are "observer + law" with
// independent discretisations; the FIR's implicit estimate starts from the preloaded
// past and zeros before it, the explicit one from uh(., 0) = 0, and both are exact from
// t = 1 on. After that start-up window (and the time the input history needs to forget
// the different inputs of the window, D1) the two inputs agree up to the discretisation.
#include "loop_support.hpp"
#include "pide/runtime_controller.hpp"
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/input_line.hpp"
#include "pide/sim/loop_setup.hpp"
#include "pide/sim/outlet_noise.hpp"
#include "pide/sim/reference_observer.hpp"
#include "pide/sim/run.hpp"
#include "pide/sim/verify.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <string>
#include <vector>

using namespace pide::sim;
using namespace pide::sim::test;

namespace {

constexpr double kStartUp_s = 1.0;  ///< both estimates exact from here on
// Agreement after the start-up, relative to max ||u|| over the window. The law's three terms
// are each about ten times ||u|| and cancel to a much smaller U, so the two first-order (in T)
// samplings of the law (the state controller's node values at t_k; the filters' mean over the
// hold) differ by a fraction of ||u||, most where the input's initial jump U_0 - U(0-) reaches
// the outlet (t = 1 + D1). Measured at T = 0.01: 0.0011 (case i) and 0.0032 (case ii).
constexpr double kAgreement = 0.08;

double e_norm_at(const RunResult& result, double t_s) {
    for (const TraceRow& row : result.trace)
        if (std::fabs(row.t_s - t_s) < 1e-9) return row.e_norm;
    return std::nan("");
}

/// One loop, two laws: the FIR controller drives the plant; beside it the state-feedback law
/// is evaluated on the reference observer's estimate with the loop's own histories (the applied
/// U, the measured y), restarted from them every step (reset + preload), so both laws answer
/// the same question at every sample.
class TwoLaws {
public:
    TwoLaws(const pide::gains::Config& outlet, const pide::gains::Config& state, const LoopSpec& spec)
        : design_(controller_design(outlet)),
          fir_(design_.parameters),
          law_(runtime_parameters(state)),
          input_(spec.period_s, spec.initial.input_history),
          initial_(spec.initial),
          period_s_(spec.period_s),
          samples_(state.sensor_count) {
        preload_loop(fir_, design_.parameters, spec);
        observer_ = std::make_unique<ReferenceObserver>(reference_observer_spec(outlet, design_), spec.plant_grid,
                                                        spec.period_s, spec.initial.outlet_history);
    }

    double operator()(std::span<const double> outlet) {
        const std::size_t k = input_.count();
        const double y = outlet.back();
        observer_->update(y, input_, static_cast<double>(k) * period_s_);
        const Plant& uh = observer_->estimate();
        const std::size_t m = samples_.size();
        for (std::size_t j = 0; j + 1 < m; ++j)
            samples_[j] = uh.value_at(static_cast<double>(j) / static_cast<double>(m - 1));
        samples_[m - 1] = y;  // the law's outlet sample and history: the measurement
        law_.reset();
        law_.preload(
            [&](std::size_t lag) {
                return lag <= k ? applied_[k - lag] : initial_.input_history(-static_cast<double>(lag - k) * period_s_);
            },
            [&](std::size_t lag) {
                return lag <= k ? measured_[k - lag]
                                : initial_.outlet_history(-static_cast<double>(lag - k) * period_s_);
            });
        explicit_inputs_.push_back(law_.step(samples_.data()));
        measured_.push_back(y);
        const double u = fir_.step(&y);
        applied_.push_back(u);
        input_.push(u);
        return u;
    }

    const std::vector<double>& explicit_inputs() const { return explicit_inputs_; }
    const ReferenceObserver& observer() const { return *observer_; }

private:
    ControllerDesign design_;
    pide::RuntimeController<double> fir_, law_;
    InputLine input_;
    InitialState initial_;
    double period_s_;
    std::vector<double> samples_, applied_, measured_, explicit_inputs_;
    std::unique_ptr<ReferenceObserver> observer_;
};

struct InputAgreement {
    double max_difference = 0.0;  ///< max |U_fir - U_explicit| over the window
    double max_input = 0.0;       ///< max |U_fir| over the window
    double rms_difference = 0.0;  ///< RMS of U_fir - U_explicit over the window
    double rms_input = 0.0;       ///< RMS of U_fir over the window
};

InputAgreement compare_inputs(const RunResult& loop, const std::vector<double>& explicit_inputs, double from_s,
                              double to_s) {
    InputAgreement g;
    std::size_t count = 0;
    for (std::size_t k = 0; k < loop.trace.size() && k < explicit_inputs.size(); ++k) {
        if (loop.trace[k].t_s < from_s - 1e-9 || loop.trace[k].t_s > to_s + 1e-9) continue;
        g.max_difference = std::max(g.max_difference, std::fabs(loop.trace[k].input - explicit_inputs[k]));
        g.max_input = std::max(g.max_input, std::fabs(loop.trace[k].input));
        g.rms_difference += (loop.trace[k].input - explicit_inputs[k]) * (loop.trace[k].input - explicit_inputs[k]);
        g.rms_input += loop.trace[k].input * loop.trace[k].input;
        ++count;
    }
    g.rms_difference = std::sqrt(g.rms_difference / static_cast<double>(count));
    g.rms_input = std::sqrt(g.rms_input / static_cast<double>(count));
    return g;
}

}  // namespace

TEST_CASE("outlet feedback in the loop: the FIR law and the explicit-observer law give the same U after t = 1") {
    for (const auto& [outlet_file, state_file] : {std::pair{"case_i_outlet_t010.conf", "case_i_t010.conf"},
                                                  std::pair{"case_ii_outlet_t010.conf", "case_ii_t010.conf"}}) {
        const pide::gains::Config outlet = test_config(outlet_file);
        const pide::gains::Config state = test_config(state_file);
        RunSettings settings;
        settings.t_end_s = 12.0;
        settings.field_times = 2;
        const LoopSpec spec = make_loop_spec(outlet, settings);
        auto laws = std::make_shared<TwoLaws>(outlet, state, spec);
        const RunResult loop = simulate(spec, [laws](std::span<const double> y) { return (*laws)(y); });
        const InputAgreement before = compare_inputs(loop, laws->explicit_inputs(), 0.0, 0.9);
        const InputAgreement after = compare_inputs(loop, laws->explicit_inputs(), kStartUp_s, settings.t_end_s);
        MESSAGE(std::string(outlet_file) << ": max |U_fir - U_explicit| on [0, 0.9] " << before.max_difference
                                         << " (max |U| " << before.max_input << "); on [" << kStartUp_s << ", 12] "
                                         << after.max_difference << " (max |U| " << after.max_input << "), RMS "
                                         << after.rms_difference << " (RMS U " << after.rms_input << ")");
        const double state_scale = max_norm_from(loop, kStartUp_s);
        MESSAGE("  max ||u|| on [1, 12] " << state_scale
                                          << ": max difference / max ||u|| = " << after.max_difference / state_scale);
        CHECK(after.max_difference <= kAgreement * state_scale);
        // Once the loop has converged (t >= 1 + t_F + 4) the two inputs are equally small.
        const InputAgreement late =
            compare_inputs(loop, laws->explicit_inputs(), 6.0 + outlet.input_delay_s + outlet.state_delay_s, 12.0);
        CHECK(late.max_difference <= 1e-4 * state_scale);
        // Before t = 1 the two estimates start from different pasts: the inputs differ by far more.
        CHECK(before.max_difference >= 10.0 * after.max_difference);
    }
}

TEST_CASE("outlet feedback in run(): the reference observer's error falls by 1e3 by t = 1.1 (T = 0.01 and 0.001)") {
    for (const char* file : {"case_i_outlet_t010.conf", "case_ii_outlet_t010.conf", "case_i_outlet_t001.conf"}) {
        const pide::gains::Config config = test_config(file);
        RunSettings settings;
        settings.t_end_s = 1.1;
        settings.field_times = 2;
        const RunResult r = run(config, Scenario::compensated, settings);
        REQUIRE(r.has_observer_error);
        const double start = e_norm_at(r, 0.0), at_1_1 = e_norm_at(r, 1.1);
        MESSAGE(std::string(file) << " (plant grid " << r.plant_grid << "): e(0) = " << start << ", e(1.1) = " << at_1_1
                                  << ", ratio " << at_1_1 / start);
        CHECK(start == doctest::Approx(std::sqrt(0.5)).epsilon(1e-6));
        CHECK(at_1_1 <= 1e-3 * start);
    }
}

TEST_CASE("outlet feedback in run(): state feedback has no observer error, outlet feedback refuses the nominal law") {
    RunSettings settings;
    settings.t_end_s = 0.5;
    settings.field_times = 2;
    const RunResult state = run(test_config("case_i_t010.conf"), Scenario::compensated, settings);
    CHECK_FALSE(state.has_observer_error);
    CHECK(std::isnan(state.trace.back().e_norm));
    const RunResult open = run(test_config("case_i_outlet_t010.conf"), Scenario::open, settings);
    CHECK_FALSE(open.has_observer_error);
    CHECK_THROWS_WITH_AS(run(test_config("case_i_outlet_t010.conf"), Scenario::nominal, settings),
                         doctest::Contains("feedback = outlet: the nominal law reads sensors along the plant"),
                         std::invalid_argument);
}

TEST_CASE("outlet noise: reproducible per seed, zero sigma changes nothing, it reaches the controller") {
    const pide::gains::Config config = test_config("case_i_outlet_t010.conf");
    RunSettings settings;
    settings.t_end_s = 3.0;
    settings.field_times = 2;
    const RunResult quiet = run(config, Scenario::compensated, settings);
    settings.noise = {0.0, 7};
    const RunResult zero = run(config, Scenario::compensated, settings);
    settings.noise = {1e-3, 7};
    const RunResult noisy = run(config, Scenario::compensated, settings);
    const RunResult again = run(config, Scenario::compensated, settings);
    settings.noise = {1e-3, 8};
    const RunResult other_seed = run(config, Scenario::compensated, settings);
    REQUIRE(quiet.trace.size() == noisy.trace.size());
    bool zero_same = true, repeated = true, seed_differs = false, input_differs = false;
    for (std::size_t k = 0; k < quiet.trace.size(); ++k) {
        zero_same =
            zero_same && zero.trace[k].input == quiet.trace[k].input && zero.trace[k].e_norm == quiet.trace[k].e_norm;
        repeated =
            repeated && again.trace[k].input == noisy.trace[k].input && again.trace[k].e_norm == noisy.trace[k].e_norm;
        seed_differs = seed_differs || other_seed.trace[k].input != noisy.trace[k].input;
        input_differs = input_differs || noisy.trace[k].input != quiet.trace[k].input;
        // The plant's outlet column stays the true one.
        if (k == 0) CHECK(noisy.trace[k].outlet == quiet.trace[k].outlet);
    }
    CHECK(zero_same);
    CHECK(repeated);
    CHECK(seed_differs);
    CHECK(input_differs);
}

TEST_CASE("outlet noise: Box-Muller on mt19937_64, standard normal moments, the first values of seed 1") {
    GaussianNoise noise({1.0, 1});
    // The engine is specified by the standard: its first output for seed 1 is fixed, so is z_0.
    std::mt19937_64 engine(1);
    const double a = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    const double b = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(1.0 - a));
    CHECK(noise.next_standard() == doctest::Approx(r * std::cos(2.0 * std::numbers::pi * b)).epsilon(1e-15));
    CHECK(noise.next_standard() == doctest::Approx(r * std::sin(2.0 * std::numbers::pi * b)).epsilon(1e-15));
    constexpr std::size_t n = 200000;
    double sum = 0.0, squares = 0.0, fourth = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const double z = noise.next_standard();
        sum += z;
        squares += z * z;
        fourth += z * z * z * z;
    }
    const double mean = sum / n, variance = squares / n - mean * mean;
    CHECK(std::fabs(mean) <= 4.0 / std::sqrt(static_cast<double>(n)));  // 4 standard errors
    CHECK(std::fabs(variance - 1.0) <= 4.0 * std::sqrt(2.0 / n));       // var of z^2 is 2
    CHECK(std::fabs(fourth / n - 3.0) <= 4.0 * std::sqrt(96.0 / n));    // E z^4 = 3, var z^4 = 96
    GaussianNoise scaled({0.5, 3});
    GaussianNoise unit({1.0, 3});
    CHECK(scaled.add_to(2.0) == doctest::Approx(2.0 + 0.5 * unit.next_standard()).epsilon(1e-15));
    GaussianNoise none({0.0, 3});
    CHECK(none.add_to(0.25) == 0.25);
}

TEST_CASE("outlet noise: sigma out of range is refused with the value") {
    for (double sigma : {-1e-3, std::nan(""), std::numeric_limits<double>::infinity(), 2e3}) {
        CHECK_THROWS_WITH_AS(GaussianNoise({sigma, 1}),
                             doctest::Contains("outlet noise: sigma must be a number in [0, 1000]"),
                             std::invalid_argument);
    }
}

TEST_CASE("outlet feedback: verify accepts both paper cases at T = 0.01") {
    for (const char* file : {"case_i_outlet_t010.conf", "case_ii_outlet_t010.conf"}) {
        const VerifyResult v = verify(test_config(file), VerifySettings{});
        MESSAGE(std::string(file) << ": growth per unit time " << v.growth_per_unit_time << " (" << v.reason << ")");
        CHECK(v.accepted);
        CHECK(v.growth_per_unit_time < 0.5);
    }
}
