// A fine period at many sensors: T = 0.0001 s, M = 101 (dy/T = 100, so R = 100
// fine nodes per gap and 100 history rows, 10^4 spatial taps) compiles as a
// pide::Controller (a gains_gen header, data/gains_fine_period.conf), and the
// one-pass spatial builder agrees with the per-coefficient definition
// s_{l,j} = h sum_m w J q_{m,l} (spatial_quadrature.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "gains_fine_period.hpp"
#include "pide/controller.hpp"
#include "pide/law_tables.hpp"
#include "pide/layout.hpp"
#include "synthetic_kernels.hpp"

namespace {

using Fine = pide::Controller<gains_fine_period::Gains>;

// Both builders, every (lag, sensor), bit for bit.
void check_one_pass_builder(std::size_t sensors, double period, pide::Quadrature rule) {
    const std::size_t factor = pide::layout::reconstruction_factor(sensors, period, true);
    const pide::LawShape shape = pide::make_law_shape({.rule = rule,
                                                       .sensor_count = sensors,
                                                       .reconstruction_factor = factor,
                                                       .period_s = period,
                                                       .input_delay_s = 0.05,
                                                       .state_delay_s = 0.07});
    std::vector<double> j1(pide::layout::spatial_node_count(sensors, factor));
    for (std::size_t i = 0; i < j1.size(); ++i)
        j1[i] = synthetic::j1_kernel(pide::layout::spatial_node_position(i, sensors, factor));
    std::vector<double> built(shape.spatial_tap_count(), -1.0);
    pide::build_spatial_coefficients(shape, j1.data(), built.data());
    for (std::size_t l = 0; l < shape.spatial.history_rows; ++l)
        for (std::size_t j = 0; j < shape.spatial.row_width; ++j)
            CHECK(built[l * shape.spatial.row_width + j] == pide::spatial_coefficient(shape.spatial, j1.data(), l, j));
}

}  // namespace

TEST_CASE("one-pass spatial builder equals the per-coefficient sums") {
    check_one_pass_builder(6, 0.05, pide::Quadrature::simpson_alt);  // dy/T = 4, whole
    check_one_pass_builder(5, 0.1, pide::Quadrature::trapezoid);     // dy/T = 2.5, fractional
    check_one_pass_builder(9, 0.0123, pide::Quadrature::simpson);    // dy/T ~ 10.16
    check_one_pass_builder(11, 0.2, pide::Quadrature::simpson_alt);  // R = 1
    check_one_pass_builder(101, 0.0001, pide::Quadrature::simpson_alt);
}

TEST_CASE("period 0.0001 s with 101 sensors compiles and its rows integrate J(1,.)") {
    static_assert(gains_fine_period::Gains::reconstruction_factor == 100);
    static_assert(Fine::kShape.spatial.history_rows == 100);
    static_assert(Fine::kSpatialTapCount == 100 * 100);
    // Each sensor's lags share one node's weight between two rows, so its row
    // sum is h sum_m w_{jR+m} J(1, y_{jR+m}), evaluated here in long double.
    const std::size_t intervals = 100 * 100;
    const long double h = 1.0L / static_cast<long double>(intervals);
    for (std::size_t j = 0; j < 100; ++j) {
        long double expected = 0.0L, magnitude = 0.0L, got = 0.0L;
        for (std::size_t m = 0; m < 100; ++m) {
            const std::size_t i = j * 100 + m;
            const long double term =
                h *
                static_cast<long double>(pide::quadrature::rule_weight(pide::Quadrature::simpson_alt, intervals, i)) *
                static_cast<long double>(gains_fine_period::j1[i]);
            expected += term;
            magnitude += std::fabs(term);
        }
        for (std::size_t l = 0; l < 100; ++l) got += Fine::kSpatialCoefficients[l * 100 + j];
        CHECK(std::fabs(static_cast<double>(got - expected)) <= 1e-13 * static_cast<double>(magnitude));
    }
    Fine controller;
    std::vector<double> ones(101, 1.0);
    const double u = controller.step(ones.data());
    CHECK(std::isfinite(u));
    CHECK(u >= -0.4);
    CHECK(u <= 0.3);
}
