// Headers generated at build time (pide_generate_gains) against the solver, and their sizes against pide::layout.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string_view>
#include <type_traits>

#include "gains_test_small_double.h"
#include "pide/controller.hpp"
#include "pide/gains/config.hpp"
#include "pide/gains/digest.hpp"
#include "pide/solver.hpp"
#include "pide/layout.hpp"
#include "pide/project_version.hpp"
#include "small_double_gains.hpp"
#include "small_float_gains.hpp"

namespace layout = pide::layout;
namespace dbl = test_gains::with_double;
namespace flt = test_gains_float;

// The contract, checked by the compiler.
static_assert(std::is_same_v<flt::Scalar, float>);
static_assert(std::is_same_v<dbl::Scalar, double>);
static_assert(flt::format_version == pide::kGainsFormatVersion);
static_assert(std::string_view(flt::Gains::generator_version) == pide::kProjectVersion);
static_assert(flt::reconstruction_factor == layout::reconstruction_factor(11, 0.05, true));
static_assert(flt::reconstruction_factor == 2);
static_assert(flt::spatial_node_count == layout::spatial_node_count(11, flt::reconstruction_factor));
static_assert(flt::outlet_lag_count == layout::delay_grid(0.73, 0.05).node_count);
static_assert(flt::input_lag_count == layout::delay_grid(0.5, 0.05).node_count);
static_assert(flt::j1.size() == flt::spatial_node_count && flt::g1.size() == flt::outlet_lag_count &&
              flt::j0.size() == flt::input_lag_count);
static_assert(flt::source_correction && flt::spatial_correction.size() == flt::spatial_correction_count &&
              flt::outlet_correction.size() == flt::outlet_correction_count);
static_assert(flt::spatial_correction_count == 2 * 10 &&
              flt::outlet_correction_count == 17);  // lags to (0.73 + 0.05)/0.05
static_assert(dbl::reconstruction_factor == 1);     // reconstruction = off
static_assert(!dbl::source_correction && dbl::spatial_correction_count == 0 && dbl::outlet_correction_count == 0);
static_assert(dbl::spatial_node_count == 7);
static_assert(dbl::outlet_lag_count == layout::delay_grid(0.4, 0.03).node_count);
static_assert(dbl::input_lag_count == layout::delay_grid(0.9, 0.03).node_count);
static_assert(dbl::quadrature == pide::Quadrature::trapezoid && flt::quadrature == pide::Quadrature::simpson_alt);
static_assert(dbl::saturation_enabled && dbl::saturation_lo == -2.0 && dbl::saturation_hi == 3.5);
static_assert(!flt::saturation_enabled && flt::output_filter_tau_s == 0.0 && dbl::output_filter_tau_s == 0.01);
static_assert(flt::Gains::j1.size() == flt::spatial_node_count && flt::Gains::j0[3] == flt::j0[3]);
static_assert(dbl::Gains::period_s == 0.03 && dbl::Gains::sensor_count == 7 && dbl::Gains::input_delay_s == 0.9);
static_assert(std::is_same_v<dbl::Gains::Scalar, double> && dbl::Gains::config_digest == dbl::config_digest);

namespace {

/// |stored - exact| within half an ulp of Scalar (the rounding of one conversion).
template <typename Scalar>
void check_rounded(Scalar stored, double exact) {
    const double half_ulp = 0.5 * static_cast<double>(std::numeric_limits<Scalar>::epsilon()) * std::fabs(exact);
    CHECK(std::fabs(static_cast<double>(stored) - exact) <= half_ulp + std::numeric_limits<double>::denorm_min());
}

/// The solver at the configuration's own grid, evaluated at the layout's nodes (not via sample_tables).
template <typename Gains>
void check_against_solver(const char* config_path, std::size_t sensors, bool reconstruction) {
    const pide::gains::Config config = pide::gains::load_config(config_path);
    CHECK(Gains::config_digest == pide::gains::config_digest(config));
    REQUIRE(config.grid.has_value());
    const pide::solver::KernelSolution solution = pide::solver::solve(config.plant(), *config.grid);
    const double d1 = config.input_delay_s, d2 = config.state_delay_s, period = config.period_s;
    const std::size_t factor = layout::reconstruction_factor(sensors, period, reconstruction);
    for (std::size_t i = 0; i < Gains::spatial_node_count; ++i)
        check_rounded(Gains::j1[i], solution.j1(layout::spatial_node_position(i, sensors, factor)));
    const auto outlet = layout::delay_grid(d2, period);
    for (std::size_t m = 0; m < Gains::outlet_lag_count; ++m)
        check_rounded(Gains::g1[m], solution.g1(1.0 - layout::lag_s(m, outlet, period) / d2));
    const auto input = layout::delay_grid(d1, period);
    for (std::size_t m = 0; m < Gains::input_lag_count; ++m)
        check_rounded(Gains::j0[m], solution.j0(layout::lag_s(m, input, period) / d1));
}

}  // namespace

TEST_CASE("generated header: float tables equal the solver's kernels within float rounding") {
    check_against_solver<flt::Gains>(PIDE_GAINS_SMALL_FLOAT_CONFIG, 11, true);
}

TEST_CASE("generated header: double tables equal the solver's kernels") {
    check_against_solver<dbl::Gains>(PIDE_GAINS_SMALL_DOUBLE_CONFIG, 7, false);
}

TEST_CASE("generated header: namespace constants and Gains members agree") {
    for (std::size_t i = 0; i < flt::spatial_node_count; ++i) CHECK(flt::Gains::j1[i] == flt::j1[i]);
    for (std::size_t m = 0; m < dbl::outlet_lag_count; ++m) CHECK(dbl::Gains::g1[m] == dbl::g1[m]);
    CHECK(flt::Gains::config_digest == flt::config_digest);
    CHECK(flt::config_digest != dbl::config_digest);
}

// Compiled as C++17 with the firmware's warning set (header_strict_check.cpp).
std::size_t strict_table_total();

TEST_CASE("generated header: compiles as C++17 with the firmware warnings") {
    CHECK(strict_table_total() ==
          flt::j1.size() + flt::g1.size() + flt::j0.size() + dbl::j1.size() + dbl::g1.size() + dbl::j0.size());
}

// The C interface of the double header (C_API; prefix: the target's name).
static_assert(GAINS_TEST_SMALL_DOUBLE_SCALAR_IS_DOUBLE == 1 &&
              GAINS_TEST_SMALL_DOUBLE_SENSOR_COUNT == dbl::sensor_count);

TEST_CASE("generated header: the C interface of a double header steps as pide::Controller does") {
    pide::Controller<dbl::Gains> reference;
    gains_test_small_double_instance instance;
    gains_test_small_double_init(&instance);
    std::array<double, dbl::sensor_count> samples{};
    bool saturated = false;
    for (int k = 0; k < 300; ++k) {
        for (std::size_t j = 0; j < samples.size(); ++j)
            samples[j] = 100.0 * std::sin(0.05 * k + static_cast<double>(j));
        if (k == 100) samples[2] = std::numeric_limits<double>::quiet_NaN();
        const double expected = reference.step(samples);
        CHECK(gains_test_small_double_step(&instance, samples.data()) == expected);
        const gains_test_small_double_step_status status = gains_test_small_double_status(&instance);
        CHECK(status.flags == reference.last_status().flags);
        CHECK(status.total_bad_samples == reference.last_status().total_bad_samples);
        saturated = saturated || (status.flags & GAINS_TEST_SMALL_DOUBLE_STATUS_SATURATED) != 0;
    }
    CHECK(saturated);  // the limits -2, 3.5 were reached
    CHECK(gains_test_small_double_status(&instance).total_bad_samples == 1);
}
