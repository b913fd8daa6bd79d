// Shared helpers for the firmware tests: parameter sets built from the
// synthetic kernels, the matching reference configuration, and sample signals.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pide/layout.hpp"
#include "pide/runtime_controller.hpp"
#include "pide/gains/source_correction.hpp"
#include "reference_law.hpp"
#include "synthetic_kernels.hpp"

namespace fixtures {

struct Case {
    std::size_t sensors = 5;
    bool reconstruct = false;
    double period_s = 0.01, input_delay_s = 0.1, state_delay_s = 0.2;
    pide::Quadrature rule = pide::Quadrature::simpson_alt;
    double filter_tau_s = 0.0;
    bool saturation = false;
    double lo = 0.0, hi = 0.0;
    bool source_correction = false;  ///< with c(x) = x (1 - x), f(x, y) = 1 + x y
    bool hold_midpoint = false;      ///< with pseudo-random correction tables (finished coefficients)
};

inline pide::RuntimeParameters parameters(const Case& c) {
    pide::RuntimeParameters p;
    p.period_s = c.period_s;
    p.input_delay_s = c.input_delay_s;
    p.state_delay_s = c.state_delay_s;
    p.sensor_count = c.sensors;
    p.reconstruction_factor = pide::layout::reconstruction_factor(c.sensors, c.period_s, c.reconstruct);
    p.quadrature = c.rule;
    p.output_filter_tau_s = c.filter_tau_s;
    p.saturation_enabled = c.saturation;
    p.saturation_lo = c.lo;
    p.saturation_hi = c.hi;
    const std::size_t nodes = pide::layout::spatial_node_count(c.sensors, p.reconstruction_factor);
    for (std::size_t i = 0; i < nodes; ++i)
        p.j1.push_back(
            synthetic::j1_kernel(pide::layout::spatial_node_position(i, c.sensors, p.reconstruction_factor)));
    const auto outlet = pide::layout::delay_grid(c.state_delay_s, c.period_s);
    for (std::size_t m = 0; m < outlet.node_count; ++m)
        p.g1.push_back(synthetic::g1_kernel(pide::layout::lag_s(m, outlet, c.period_s) / c.state_delay_s));
    const auto input = pide::layout::delay_grid(c.input_delay_s, c.period_s);
    for (std::size_t m = 0; m < input.node_count; ++m)
        p.j0.push_back(synthetic::j0_kernel(pide::layout::lag_s(m, input, c.period_s) / c.input_delay_s));
    if (c.source_correction) {
        p.source_correction = true;
        const pide::LawShape shape = pide::make_law_shape({.rule = c.rule,
                                                           .sensor_count = c.sensors,
                                                           .reconstruction_factor = p.reconstruction_factor,
                                                           .period_s = c.period_s,
                                                           .input_delay_s = c.input_delay_s,
                                                           .state_delay_s = c.state_delay_s,
                                                           .source_correction = true});
        pide::gains::SourceCorrectionTables tables = pide::gains::build_source_correction(
            shape, p.j1.data(), [](double x) { return x * (1.0 - x); }, [](double x, double y) { return 1.0 + x * y; });
        p.spatial_correction = std::move(tables.spatial);
        p.outlet_correction = std::move(tables.outlet);
    }
    if (c.hold_midpoint) {
        p.hold_midpoint = true;
        const pide::LawShape shape = pide::law_shape(p);
        p.spatial_correction.resize(shape.spatial_correction_length());
        p.outlet_correction.resize(shape.outlet_correction_length);
        for (std::size_t i = 0; i < p.spatial_correction.size(); ++i)
            p.spatial_correction[i] = 0.01 * std::sin(1.0 + 0.37 * static_cast<double>(i));
        for (std::size_t l = 0; l < p.outlet_correction.size(); ++l)
            p.outlet_correction[l] = 0.01 * std::cos(2.0 + 0.53 * static_cast<double>(l));
        p.jump_correction.resize(shape.jump_correction_length());
        for (std::size_t m = 0; m < p.jump_correction.size(); ++m)
            p.jump_correction[m] = 0.02 * std::cos(0.7 + 1.1 * static_cast<double>(m));
    }
    return p;
}

template <class T>
std::vector<reference::Real> as_real(const T& values) {
    std::vector<reference::Real> out;
    for (auto v : values) out.push_back(static_cast<reference::Real>(v));
    return out;
}

inline reference::Config reference_config(const pide::RuntimeParameters& p) {
    reference::Config r;
    r.j1 = as_real(p.j1);
    r.g1 = as_real(p.g1);
    r.j0 = as_real(p.j0);
    r.spatial_correction = as_real(p.spatial_correction);
    r.outlet_correction = as_real(p.outlet_correction);
    r.jump_correction = as_real(p.jump_correction);
    r.period_s = p.period_s;
    r.input_delay_s = p.input_delay_s;
    r.state_delay_s = p.state_delay_s;
    r.sensor_count = p.sensor_count;
    r.reconstruction_factor = p.reconstruction_factor;
    r.rule = p.quadrature;
    r.filter_tau_s = p.output_filter_tau_s;
    r.saturation = p.saturation_enabled;
    r.lo = p.saturation_lo;
    r.hi = p.saturation_hi;
    r.max_bad_outlet = p.max_bad_outlet_steps;
    r.safe_output = p.safe_output;
    r.hold_midpoint = p.hold_midpoint;
    return r;
}

/// A smooth travelling wave plus a deterministic pseudo-random part.
inline double sample(std::size_t j, std::size_t sensors, std::size_t k, double period_s) {
    const double y = static_cast<double>(j) / static_cast<double>(sensors - 1);
    const double t = static_cast<double>(k) * period_s;
    std::uint32_t h = static_cast<std::uint32_t>(k * 2654435761u) ^ static_cast<std::uint32_t>(j * 40503u + 17u);
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    const double noise = static_cast<double>(h % 2001u) / 1000.0 - 1.0;
    return std::sin(0.7 + 3.1 * (y - t)) + 0.3 * std::cos(11.0 * t + 2.0 * y) + 0.2 * noise;
}

/// 108 shapes: three rules, 2..10 sensors, whole and fractional delays whose
/// history lengths cover every residue mod 8.
inline std::vector<Case> shape_sweep() {
    std::vector<Case> cases;
    const pide::Quadrature rules[] = {pide::Quadrature::simpson_alt, pide::Quadrature::simpson,
                                      pide::Quadrature::trapezoid};
    std::size_t variant = 0;
    for (pide::Quadrature rule : rules) {
        for (std::size_t sensors = 2; sensors <= 10; ++sensors) {
            for (int fraction = 0; fraction < 4; ++fraction) {
                Case c;
                c.rule = rule;
                c.sensors = sensors;
                c.period_s = 0.01;
                // Whole and fractional delays, history lengths covering every residue mod 8.
                c.state_delay_s = 0.01 * (static_cast<double>(3 + variant % 13) + 0.25 * fraction);
                c.input_delay_s = 0.01 * (static_cast<double>(1 + (variant * 7) % 11) + 0.3 * (fraction % 2));
                cases.push_back(c);
                ++variant;
            }
        }
    }
    return cases;
}

}  // namespace fixtures
