// Synthetic gains headers for the firmware tests: the same names and layout
// as a gains_gen header (pide/gains_format.hpp), tables sampled from simple
// closed-form kernels instead of the kernel solver.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "pide/gains_format.hpp"
#include "pide/layout.hpp"

namespace synthetic {

// Smooth stand-ins for J(1,y), G(1,1-s) and J(s,0), of the paper's magnitudes.
constexpr double j1_kernel(double y) { return -3.5 + 0.4 * y + 1.2 * y * y + 1.9 * y * y * y * (1.0 - 0.5 * y); }
constexpr double g1_kernel(double s) { return -3.7 + 0.6 * s - 1.4 * s * s + 0.9 * s * s * s; }
constexpr double j0_kernel(double s) { return -0.9 + 0.5 * s + 0.3 * s * s; }

template <class Scalar, std::size_t N>
constexpr std::array<Scalar, N> spatial_table(std::size_t sensor_count, std::size_t factor) {
    std::array<Scalar, N> t{};
    for (std::size_t i = 0; i < N; ++i)
        t[i] = static_cast<Scalar>(j1_kernel(pide::layout::spatial_node_position(i, sensor_count, factor)));
    return t;
}

template <class Scalar, std::size_t N>
constexpr std::array<Scalar, N> lag_table(double delay_s, double period_s, double (*kernel)(double)) {
    const pide::layout::DelayGrid grid = pide::layout::delay_grid(delay_s, period_s);
    std::array<Scalar, N> t{};
    for (std::size_t m = 0; m < N; ++m) t[m] = static_cast<Scalar>(kernel(pide::layout::lag_s(m, grid, period_s) / delay_s));
    return t;
}

}  // namespace synthetic

// Defines namespace NS as a generated header would, with the synthetic kernels.
#define PIDE_TEST_GAINS(NS, SCALAR, D1, D2, T, M, RECONSTRUCT, RULE, TAU, SAT_ON, SAT_LO, SAT_HI, VERSION)       \
    namespace NS {                                                                                               \
    inline constexpr std::uint32_t format_version = VERSION;                                                     \
    inline constexpr std::uint64_t config_digest = 0x1234ULL;                                                    \
    using Scalar = SCALAR;                                                                                       \
    inline constexpr double input_delay_s = D1;                                                                  \
    inline constexpr double state_delay_s = D2;                                                                  \
    inline constexpr double period_s = T;                                                                        \
    inline constexpr std::size_t sensor_count = M;                                                               \
    inline constexpr pide::Quadrature quadrature = pide::Quadrature::RULE;                                       \
    inline constexpr double output_filter_tau_s = TAU;                                                           \
    inline constexpr bool saturation_enabled = SAT_ON;                                                           \
    inline constexpr double saturation_lo = SAT_LO, saturation_hi = SAT_HI;                                      \
    inline constexpr std::size_t reconstruction_factor = pide::layout::reconstruction_factor(M, T, RECONSTRUCT); \
    inline constexpr std::size_t spatial_node_count = pide::layout::spatial_node_count(M, reconstruction_factor); \
    inline constexpr std::size_t outlet_lag_count = pide::layout::delay_grid(D2, T).node_count;                  \
    inline constexpr std::size_t input_lag_count = pide::layout::delay_grid(D1, T).node_count;                   \
    inline constexpr std::array<Scalar, spatial_node_count> j1 =                                                 \
        synthetic::spatial_table<Scalar, spatial_node_count>(M, reconstruction_factor);                          \
    inline constexpr std::array<Scalar, outlet_lag_count> g1 =                                                   \
        synthetic::lag_table<Scalar, outlet_lag_count>(D2, T, synthetic::g1_kernel);                             \
    inline constexpr std::array<Scalar, input_lag_count> j0 =                                                    \
        synthetic::lag_table<Scalar, input_lag_count>(D1, T, synthetic::j0_kernel);                              \
    inline constexpr bool source_correction = false;                                                             \
    inline constexpr std::size_t spatial_correction_count = 0;                                                   \
    inline constexpr std::size_t outlet_correction_count = 0;                                                    \
    inline constexpr std::array<Scalar, 0> spatial_correction{};                                                 \
    inline constexpr std::array<Scalar, 0> outlet_correction{};                                                  \
    struct Gains {                                                                                               \
        using Scalar = NS::Scalar;                                                                               \
        static constexpr std::uint32_t format_version = NS::format_version;                                      \
        static constexpr std::uint64_t config_digest = NS::config_digest;                                        \
        static constexpr double input_delay_s = NS::input_delay_s;                                               \
        static constexpr double state_delay_s = NS::state_delay_s;                                               \
        static constexpr double period_s = NS::period_s;                                                         \
        static constexpr std::size_t sensor_count = NS::sensor_count;                                            \
        static constexpr pide::Quadrature quadrature = NS::quadrature;                                           \
        static constexpr double output_filter_tau_s = NS::output_filter_tau_s;                                   \
        static constexpr bool saturation_enabled = NS::saturation_enabled;                                       \
        static constexpr double saturation_lo = NS::saturation_lo;                                               \
        static constexpr double saturation_hi = NS::saturation_hi;                                               \
        static constexpr std::size_t reconstruction_factor = NS::reconstruction_factor;                          \
        static constexpr std::size_t spatial_node_count = NS::spatial_node_count;                                \
        static constexpr std::size_t outlet_lag_count = NS::outlet_lag_count;                                    \
        static constexpr std::size_t input_lag_count = NS::input_lag_count;                                      \
        static constexpr const std::array<Scalar, spatial_node_count>& j1 = NS::j1;                              \
        static constexpr const std::array<Scalar, outlet_lag_count>& g1 = NS::g1;                                \
        static constexpr const std::array<Scalar, input_lag_count>& j0 = NS::j0;                                 \
        static constexpr bool source_correction = NS::source_correction;                                         \
        static constexpr std::size_t spatial_correction_count = 0;                                               \
        static constexpr std::size_t outlet_correction_count = 0;                                                \
        static constexpr const std::array<Scalar, 0>& spatial_correction = NS::spatial_correction;               \
        static constexpr const std::array<Scalar, 0>& outlet_correction = NS::outlet_correction;                 \
    };                                                                                                           \
    }
