// The discrete law evaluated exactly (long double) on a controller's own
// coefficient tables, for the float tests: lag l of step k is read straight
// from the record of samples and applied inputs (no rings). Before the first
// step the sensor rows hold the first step's samples (the controller's
// priming) and the outlet and input histories are 0 (reset()).
//
//     U_k = g (sum_{l,j} s_{l,j} u_j(k-l) + sum_l o_l u_out(k-l) + sum_{l>=1} c_l U(k-l))
//
// With the jump ring (hold_midpoint) every sample is read as z = u - h, the half
// jump h = (U(k - N - j q) - U(k - N - j q - 1))/2 of the held input that passes it
// (jump_history.hpp), and the sum adds the jump coefficients times the half jumps of
// the outlet samples at lags D2/T + m, m < R.
//
// With the coefficients fixed, what differs between this and the float step
// is only the rounding of the multiply-adds and of the final scaling.
#pragma once

#include <cstddef>
#include <vector>

#include "pide/controller_core.hpp"

namespace exact_sum {

using Real = long double;

struct Value {
    Real u = 0;             ///< the exact U_k of the law with these coefficients
    Real sum_of_terms = 0;  ///< g sum |coefficient x history value|
};

/// samples[k] = the M samples of step k; applied[k] = the value step k returned.
template <class TableScalar, class Scalar>
Value law_value(const pide::LawTables<TableScalar>& t, const std::vector<std::vector<Scalar>>& samples,
                const std::vector<Scalar>& applied, std::size_t k) {
    Real sum = 0, magnitude = 0;
    auto add = [&](TableScalar c, Scalar x) {
        const Real term = static_cast<Real>(c) * static_cast<Real>(x);
        sum += term;
        magnitude += term < 0 ? -term : term;
    };
    const auto input = [&](long step) {
        return step >= 0 ? static_cast<Real>(applied[static_cast<std::size_t>(step)]) : Real(0);
    };
    // The half jump at sensor j (j = width: the outlet) during step s.
    const auto half_jump = [&](std::size_t s, std::size_t j) {
        if (t.jump_slots == 0) return Real(0);
        const long lag = static_cast<long>(t.inlet_lag + j * t.jump_stride);
        const long at = static_cast<long>(s) - lag;
        return Real(0.5) * (input(at) - input(at - 1));
    };
    const auto stored = [&](std::size_t s, std::size_t j) {
        return static_cast<Real>(samples[s][j]) - half_jump(s, j);
    };
    auto add_exact = [&](TableScalar c, Real x) {
        const Real term = static_cast<Real>(c) * x;
        sum += term;
        magnitude += term < 0 ? -term : term;
    };
    for (std::size_t l = 0; l < t.sensor_row_count; ++l) {
        const std::size_t s = l <= k ? k - l : 0;
        for (std::size_t j = 0; j < t.sensor_row_width; ++j)
            add_exact(t.spatial_coefficients[l * t.sensor_row_width + j], stored(s, j));
    }
    for (std::size_t l = 0; l < t.outlet_tap_count; ++l)
        add_exact(t.outlet_coefficients[l], l <= k ? stored(k - l, t.sensor_row_width) : Real(0));
    for (std::size_t l = 1; l <= t.input_tap_count; ++l)
        add(t.input_coefficients[l - 1], l <= k ? applied[k - l] : Scalar(0));
    for (std::size_t m = t.jump_end_lag; m < t.jump_slots; ++m) {
        const std::size_t outlet_lag = m - t.jump_stride * t.sensor_row_width;  // D2/T + m
        if (outlet_lag <= k)
            add_exact(t.jump_coefficients[m - t.jump_end_lag], half_jump(k - outlet_lag, t.sensor_row_width));
    }
    const Real gain = static_cast<Real>(t.implicit_gain);
    return {sum * gain, magnitude * (gain < 0 ? -gain : gain)};
}

struct Errors {
    double of_value = 0;  ///< max |U - U_exact| / |U_exact| over steps with |U_exact| >= floor x sum |terms|
    double of_terms = 0;  ///< max |U - U_exact| / sum |terms| over all steps
    std::size_t steps_compared = 0;
};

/// Runs `step` on sample(j, k) for `steps` steps (a fresh controller with no
/// output filter, saturation or bad samples) and compares each output with law_value.
template <class Scalar, class Step, class Sample>
Errors compare(const pide::LawTables<Scalar>& t, Step&& step, Sample&& sample, std::size_t steps, double floor) {
    const std::size_t m = t.sensor_row_width + 1;
    std::vector<std::vector<Scalar>> samples;
    std::vector<Scalar> applied;
    Errors e;
    for (std::size_t k = 0; k < steps; ++k) {
        samples.emplace_back(m);
        for (std::size_t j = 0; j < m; ++j) samples.back()[j] = static_cast<Scalar>(sample(j, k));
        applied.push_back(step(samples.back().data()));
        const Value exact = law_value(t, samples, applied, k);
        const Real diff = static_cast<Real>(applied.back()) - exact.u;
        const double error = static_cast<double>(diff < 0 ? -diff : diff);
        const double scale = static_cast<double>(exact.sum_of_terms);
        const double value = static_cast<double>(exact.u < 0 ? -exact.u : exact.u);
        if (scale > 0) e.of_terms = error / scale > e.of_terms ? error / scale : e.of_terms;
        if (value >= floor * scale && value > 0) {
            e.of_value = error / value > e.of_value ? error / value : e.of_value;
            ++e.steps_compared;
        }
    }
    return e;
}

}  // namespace exact_sum
