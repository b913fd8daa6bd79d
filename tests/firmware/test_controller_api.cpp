// The three controllers have one API (controller_front_end.hpp): every public
// member is called on pide::Controller, pide::OutletController and
// pide::RuntimeController, and the run-time controller built from the same
// header (pide::runtime_parameters_of) agrees with the compiled one in every
// answer, bit for bit, through preload, faults, reset and steps.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "gains_plausible_outlet.hpp"
#include "pide/controller.hpp"
#include "pide/outlet_controller.hpp"
#include "pide/runtime_controller.hpp"
#include "pide_test_case_i.hpp"

namespace {

/// Sample j of step k: a smooth field with a bad value now and then (NaN, then out of range).
double sample(std::size_t j, std::size_t k) {
    if (k % 23 == 7 && j == 0) return std::nan("");
    return 0.3 * std::sin(0.7 * static_cast<double>(k) + 0.4 * static_cast<double>(j)) + (k % 31 == 11 ? 50.0 : 0.0);
}

double past_input(std::size_t lag) { return 0.1 * std::cos(0.3 * static_cast<double>(lag)); }
double past_outlet(std::size_t lag) { return 0.2 * std::sin(0.2 * static_cast<double>(lag)); }

template <class Scalar>
bool same_bits(Scalar a, Scalar b) {
    return std::memcmp(&a, &b, sizeof(Scalar)) == 0;
}

bool same_status(const pide::StepStatus& a, const pide::StepStatus& b) {
    return std::memcmp(&a, &b, sizeof(pide::StepStatus)) == 0;
}

/// n entries of x and y alike byte for byte (a null pointer only where the other is null, or n = 0).
template <class T>
bool same_run(const T* x, const T* y, std::size_t n) {
    if (n == 0) return true;
    if (x == nullptr || y == nullptr) return x == y;
    return std::memcmp(x, y, n * sizeof(T)) == 0;
}

/// The exponential sums of one ring alike: segments, modes and direct blocks (or both none).
template <class Scalar>
bool same_sums(const pide::ExponentialTables<Scalar>* a, const pide::ExponentialTables<Scalar>* b) {
    if (a == nullptr || b == nullptr) return a == b;
    std::size_t real = 0, pairs = 0;
    for (std::size_t s = 0; s < a->segment_count; ++s) {
        real += a->segments[s].real_mode_count;
        pairs += a->segments[s].pair_mode_count;
    }
    return a->segment_count == b->segment_count && a->direct_blocks == b->direct_blocks &&
           same_run(a->segments, b->segments, a->segment_count) && same_run(a->real_modes, b->real_modes, real) &&
           same_run(a->pair_modes, b->pair_modes, pairs) &&
           same_run(a->direct_block_lags, b->direct_block_lags, a->direct_blocks) &&
           same_run(a->direct_block_coefficients, b->direct_block_coefficients,
                    pide::kDirectBlockLags * a->direct_blocks);
}

/// The tables the steps read alike (with exponential sums a ring's dot-product coefficients are
/// not read; the compiled controllers do not store them).
template <class Scalar>
bool same_tables(const pide::LawTables<Scalar>& a, const pide::LawTables<Scalar>& b) {
    return a.sensor_row_width == b.sensor_row_width && a.sensor_row_count == b.sensor_row_count &&
           a.outlet_tap_count == b.outlet_tap_count && a.input_tap_count == b.input_tap_count &&
           a.outlet_jump_lag == b.outlet_jump_lag && a.inlet_lag == b.inlet_lag && a.jump_stride == b.jump_stride &&
           a.jump_slots == b.jump_slots && a.jump_end_lag == b.jump_end_lag &&
           same_bits(a.implicit_gain, b.implicit_gain) &&
           same_run(a.spatial_coefficients, b.spatial_coefficients, a.sensor_row_count * a.sensor_row_width) &&
           (a.outlet_sums != nullptr || same_run(a.outlet_coefficients, b.outlet_coefficients, a.outlet_tap_count)) &&
           (a.input_sums != nullptr || same_run(a.input_coefficients, b.input_coefficients, a.input_tap_count)) &&
           same_run(a.jump_coefficients, b.jump_coefficients, a.jump_slots - a.jump_end_lag) &&
           same_sums(a.outlet_sums, b.outlet_sums) && same_sums(a.input_sums, b.input_sums);
}

/// Every member of the API on a compiled controller and the run-time one of the same header.
template <class Compiled, class StepCompiled>
void check_one_api(Compiled& compiled, pide::RuntimeController<typename Compiled::scalar_type>& runtime,
                   StepCompiled step_compiled) {
    using Scalar = typename Compiled::scalar_type;
    CHECK(compiled.sensor_count() == runtime.sensor_count());
    CHECK(compiled.tap_count() == runtime.tap_count());
    CHECK(compiled.outlet_tap_count() == runtime.outlet_tap_count());
    CHECK(compiled.input_tap_count() == runtime.input_tap_count());
    CHECK(compiled.tap_count() == Compiled::kTapCount);
    CHECK(compiled.law_shape().jump_slots == runtime.law_shape().jump_slots);
    CHECK(compiled.law_shape().tap_count() == runtime.law_shape().tap_count());
    CHECK(same_tables(compiled.law_tables(), runtime.law_tables()));

    pide::FaultPolicy<Scalar> policy;
    policy.max_bad_outlet_steps = 2;
    policy.safe_output = Scalar(0.25);
    compiled.set_fault_policy(policy);
    runtime.set_fault_policy(policy);
    CHECK(compiled.fault_policy().max_bad_outlet_steps == 2);
    CHECK(runtime.fault_policy().max_bad_outlet_steps == 2);
    CHECK(same_bits(compiled.fault_policy().safe_output, runtime.fault_policy().safe_output));

    const std::size_t m = compiled.sensor_count();
    std::vector<Scalar> samples(m);
    const auto run = [&](std::size_t steps, const char* what) {
        std::size_t mismatches = 0;
        std::size_t flagged = 0;
        for (std::size_t k = 0; k < steps; ++k) {
            for (std::size_t j = 0; j < m; ++j) samples[j] = static_cast<Scalar>(sample(j, k));
            const Scalar a = step_compiled(compiled, samples.data());
            const Scalar b = runtime.step(samples);
            if (!same_bits(a, b) || !same_bits(a, compiled.last_applied()) || !same_bits(b, runtime.last_applied()) ||
                !same_status(compiled.last_status(), runtime.last_status()))
                ++mismatches;
            if (runtime.last_status().flags != pide::kStatusOk) ++flagged;
        }
        INFO(what);
        CHECK(mismatches == 0);
        CHECK(flagged > 0);  // the bad samples were seen
    };
    const auto in = [](std::size_t lag) { return static_cast<Scalar>(past_input(lag)); };
    const auto out = [](std::size_t lag) { return static_cast<Scalar>(past_outlet(lag)); };

    run(3 * compiled.tap_count() / (m > 1 ? m : 1) + 50, "from construction");
    compiled.reset();
    runtime.reset();
    CHECK(compiled.last_status().total_bad_samples == 0);
    run(40, "after reset");
    for (pide::PastInput past : {pide::PastInput::held, pide::PastInput::continuous}) {
        compiled.reset();
        runtime.reset();
        compiled.preload(in, out, past);
        runtime.preload(in, out, past);
        CHECK(same_bits(compiled.last_applied(), runtime.last_applied()));
        run(60, past == pide::PastInput::held ? "after a held preload" : "after a continuous preload");
    }
}

}  // namespace

TEST_CASE("controller API: Controller and RuntimeController answer alike (paper case (i), hold_midpoint)") {
    using Gains = pide_case_i::Gains;
    static pide::Controller<Gains, double> compiled;
    pide::RuntimeController<double> runtime(pide::runtime_parameters_of<Gains>());
    REQUIRE(compiled.law_shape().jump_slots > 0);
    check_one_api(compiled, runtime, [](auto& c, const double* s) { return c.step(s); });
}

TEST_CASE("controller API: OutletController and RuntimeController answer alike (outlet feedback)") {
    using Gains = gains_plausible_outlet::Gains;
    static pide::OutletController<Gains, double> compiled;
    pide::RuntimeController<double> runtime(pide::runtime_parameters_of<Gains>());
    REQUIRE(compiled.sensor_count() == 1);
    check_one_api(compiled, runtime, [](auto& c, const double* s) { return c.step(s[0]); });
}
