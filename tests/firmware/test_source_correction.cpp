// The source-term correction of the transport reconstruction against a
// closed-form solution of the plant. u(x, t) = exp(lambda t + mu x) solves
//
//     u_t + u_x = c(x) u(1, t - D2) + \int_x^1 f(x, eta) u(eta, t) deta
//
// for f(x, eta) = k (1 + x) exp(-mu eta) (so \int_x^1 f u deta = k (1 + x)(1 - x) e^{lambda t})
// and c(x) = e^{lambda D2 - mu} [(lambda + mu) e^{mu x} - k (1 + x)(1 - x)].
// The law's spatial part (spatial coefficients on the sensor histories, plus
// the spatial and correction parts of the outlet coefficients, g1 = 0) must
// approximate \int_0^1 J(y) u(y, t) dy, J(y) = 1 + y, in closed form.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "pide/law_tables.hpp"
#include "pide/layout.hpp"
#include "pide/gains/source_correction.hpp"

namespace {

constexpr double kLambda = 0.4;
constexpr double kMu = 1.3;
constexpr double kCoupling = 0.8;  // k
constexpr double kStateDelay = 0.37;
constexpr double kTime = 2.0;

double solution(double x, double t) { return std::exp(kLambda * t + kMu * x); }
double plant_c(double x) {
    return std::exp(kLambda * kStateDelay - kMu) *
           ((kLambda + kMu) * std::exp(kMu * x) - kCoupling * (1.0 + x) * (1.0 - x));
}
double plant_f(double x, double eta) { return kCoupling * (1.0 + x) * std::exp(-kMu * eta); }
double kernel_j(double y) { return 1.0 + y; }
double exact_integral(double t) {
    const double mu2 = kMu * kMu;
    return std::exp(kLambda * t) * (std::exp(kMu) * (2.0 / kMu - 1.0 / mu2) - (1.0 / kMu - 1.0 / mu2));
}

/// |law's spatial part - exact| at kTime for M sensors and period T.
double spatial_error(std::size_t sensors, double period_s, bool correction,
                     pide::Quadrature rule = pide::Quadrature::simpson_alt) {
    const std::size_t factor = pide::layout::reconstruction_factor(sensors, period_s, true);
    REQUIRE(factor > 1);
    const pide::LawShape shape = pide::make_law_shape({.rule = rule,
                                                       .sensor_count = sensors,
                                                       .reconstruction_factor = factor,
                                                       .period_s = period_s,
                                                       .input_delay_s = 1.0,
                                                       .state_delay_s = kStateDelay,
                                                       .source_correction = correction});
    REQUIRE(shape.source_correction == correction);
    std::vector<double> j1(pide::layout::spatial_node_count(sensors, factor));
    for (std::size_t i = 0; i < j1.size(); ++i)
        j1[i] = kernel_j(pide::layout::spatial_node_position(i, sensors, factor));
    const std::vector<double> g1(pide::layout::delay_grid(kStateDelay, period_s).node_count, 0.0);
    const pide::gains::SourceCorrectionTables tables =
        pide::gains::build_source_correction(shape, j1.data(), plant_c, plant_f);
    CHECK(tables.spatial.size() == shape.spatial_correction_length());
    CHECK(tables.outlet.size() == shape.outlet_correction_length);
    std::vector<double> spatial(shape.spatial_tap_count()), outlet(shape.outlet_tap_count());
    pide::build_spatial_coefficients(shape, j1.data(), spatial.data(), tables.spatial.data());
    pide::build_outlet_coefficients(shape, g1.data(), j1.data(), outlet.data(), tables.outlet.data());
    const std::size_t width = shape.spatial.row_width;
    double law = 0.0;
    for (std::size_t lag = 0; lag < shape.spatial.history_rows; ++lag)
        for (std::size_t k = 0; k < width; ++k)
            law += spatial[lag * width + k] * solution(static_cast<double>(k) / static_cast<double>(sensors - 1),
                                                       kTime - static_cast<double>(lag) * period_s);
    for (std::size_t lag = 0; lag < outlet.size(); ++lag)
        law += outlet[lag] * solution(1.0, kTime - static_cast<double>(lag) * period_s);
    return std::fabs(law - exact_integral(kTime));
}

}  // namespace

TEST_CASE("source correction: closed-form plant solution, plain error O(dy), corrected O(dy^3)") {
    const std::size_t gaps[] = {10, 20, 40, 80};
    double plain[4] = {}, corrected[4] = {};
    for (std::size_t n = 0; n < 4; ++n) {
        const double period = 1.0 / (4.0 * static_cast<double>(gaps[n]));  // R = 4, lag per node 1
        plain[n] = spatial_error(gaps[n] + 1, period, false);
        corrected[n] = spatial_error(gaps[n] + 1, period, true);
        MESSAGE("dy = 1/" << gaps[n] << ": plain " << plain[n] << ", corrected " << corrected[n]);
        CHECK(corrected[n] < 0.05 * plain[n]);
    }
    for (std::size_t n = 1; n < 4; ++n) {
        const double plain_order = std::log2(plain[n - 1] / plain[n]);
        const double corrected_order = std::log2(corrected[n - 1] / corrected[n]);
        MESSAGE("halving to dy = 1/" << gaps[n] << ": plain order " << plain_order << ", corrected order "
                                     << corrected_order);
        CHECK(plain_order > 0.9);
        CHECK(plain_order < 1.1);
        CHECK(corrected_order > 2.7);
    }
}

TEST_CASE("source correction: fractional lag per node (dy/T not whole) and the trapezoid rule") {
    // M = 21, T = 0.02: R = 3, each fine node 0.833 periods behind its neighbour.
    const double plain = spatial_error(21, 0.02, false);
    const double corrected = spatial_error(21, 0.02, true);
    MESSAGE("dy/T = 2.5: plain " << plain << ", corrected " << corrected);
    CHECK(corrected < 0.05 * plain);
    const double plain_trapezoid = spatial_error(21, 0.02, false, pide::Quadrature::trapezoid);
    const double corrected_trapezoid = spatial_error(21, 0.02, true, pide::Quadrature::trapezoid);
    MESSAGE("trapezoid: plain " << plain_trapezoid << ", corrected " << corrected_trapezoid);
    CHECK(corrected_trapezoid < 0.05 * plain_trapezoid);
}

TEST_CASE("source correction: nothing to correct without reconstruction") {
    const pide::LawShape shape = pide::make_law_shape({.rule = pide::Quadrature::simpson_alt,
                                                       .sensor_count = 11,
                                                       .reconstruction_factor = 1,
                                                       .period_s = 0.1,
                                                       .input_delay_s = 1.0,
                                                       .state_delay_s = 0.5,
                                                       .source_correction = true});
    CHECK_FALSE(shape.source_correction);
    CHECK(shape.outlet_tap_count() == shape.outlet.history_length);
    const std::vector<double> j1(11, 1.0);
    const pide::gains::SourceCorrectionTables tables =
        pide::gains::build_source_correction(shape, j1.data(), plant_c, plant_f);
    CHECK(tables.spatial.empty());
    CHECK(tables.outlet.empty());
}
