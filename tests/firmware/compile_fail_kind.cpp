// Must NOT compile unless neither break is defined: a controller given a
// header of the other feedback kind (PIDE_BREAK_OUTLET_IN_STATE: an outlet
// header in pide::Controller; PIDE_BREAK_STATE_IN_OUTLET: a state header in
// pide::OutletController), or a header of the previous format, which lacks
// the constants of this one (PIDE_BREAK_STALE_FORMAT), is rejected by a
// static_assert naming the problem.
#include <array>
#include <cstddef>
#include <cstdint>

#include "pide/controller.hpp"
#include "pide/outlet_controller.hpp"

namespace {

struct SettingsOfBoth {
    using Scalar = float;
    static constexpr std::uint32_t format_version = pide::kGainsFormatVersion;
    static constexpr std::uint64_t config_digest = 0x2ULL;
    static constexpr double input_delay_s = 0.04;
    static constexpr double state_delay_s = 0.03;
    static constexpr double period_s = 0.01;
    static constexpr pide::Quadrature quadrature = pide::Quadrature::trapezoid;
    static constexpr double output_filter_tau_s = 0.0;
    static constexpr bool saturation_enabled = false;
    static constexpr double saturation_lo = 0.0, saturation_hi = 0.0;
    static constexpr bool sensor_range_enabled = false;
    static constexpr double sensor_range_lo = 0.0, sensor_range_hi = 0.0;
    static constexpr bool command_limit_enabled = false;
    static constexpr double command_limit = 0.0;
    static constexpr std::size_t reconstruction_factor = 1;
    static constexpr bool source_correction = false;
    static constexpr bool hold_midpoint = false;
    static constexpr std::size_t spatial_correction_count = 0, outlet_correction_count = 0, jump_correction_count = 0;
    static constexpr std::array<float, 0> spatial_correction{}, outlet_correction{}, jump_correction{};
};

struct DirectHistorySums {
    static constexpr pide::HistorySums history_sums = pide::HistorySums::direct;
    static constexpr std::size_t outlet_history_words = 0, input_history_words = 0;
    static constexpr std::array<float, 0> outlet_history_sums{}, input_history_sums{};
};

struct OutletHeader : SettingsOfBoth, DirectHistorySums {
    static constexpr double input_delay_s = 0.5;
    static constexpr double period_s = 0.5;
    static constexpr std::size_t outlet_jump_lag = 3;  // (1 + D1)/T
    static constexpr std::size_t sensor_count = 1;
    static constexpr std::size_t spatial_node_count = 0, outlet_lag_count = 0, input_lag_count = 0;
    static constexpr std::array<float, 0> j1{}, g1{}, j0{};
    static constexpr pide::Feedback feedback = pide::Feedback::outlet;
    static constexpr std::size_t outlet_filter_count = 3, input_filter_count = 5;
    static constexpr std::array<float, 3> k_y{-1.0f, -0.5f, -0.25f};
    static constexpr std::array<float, 5> k_u{0.1f, 0.05f, 0.02f, 0.01f, 0.005f};
};

struct StateHeader : SettingsOfBoth, DirectHistorySums {
    static constexpr std::size_t sensor_count = 2;
    static constexpr std::size_t spatial_node_count = 2, outlet_lag_count = 4, input_lag_count = 5;
    static constexpr std::array<float, 2> j1{-1.0f, -0.5f};
    static constexpr std::array<float, 4> g1{-1.0f, -1.0f, -1.0f, -1.0f};
    static constexpr std::array<float, 5> j0{-0.5f, -0.5f, -0.5f, -0.5f, -0.5f};
    static constexpr pide::Feedback feedback = pide::Feedback::state;
    static constexpr std::size_t outlet_filter_count = 0, input_filter_count = 0;
    static constexpr std::size_t outlet_jump_lag = 0;
    static constexpr std::array<float, 0> k_y{}, k_u{};
};

/// What a header of format 4 held: the feedback kind, filters and outlet_jump_lag, no history sums.
struct StaleHeader : SettingsOfBoth {
    static constexpr std::uint32_t format_version = 4;
    static constexpr std::size_t outlet_jump_lag = 0;
    static constexpr std::size_t sensor_count = 2;
    static constexpr std::size_t spatial_node_count = 2, outlet_lag_count = 4, input_lag_count = 5;
    static constexpr std::array<float, 2> j1{-1.0f, -0.5f};
    static constexpr std::array<float, 4> g1{-1.0f, -1.0f, -1.0f, -1.0f};
    static constexpr std::array<float, 5> j0{-0.5f, -0.5f, -0.5f, -0.5f, -0.5f};
    static constexpr pide::Feedback feedback = pide::Feedback::state;
    static constexpr std::size_t outlet_filter_count = 0, input_filter_count = 0;
    static constexpr std::array<float, 0> k_y{}, k_u{};
};

}  // namespace

int main() {
#if defined(PIDE_BREAK_OUTLET_IN_STATE)
    pide::Controller<OutletHeader> controller;
    std::array<float, 1> samples{};
    return controller.step(samples.data()) == 0.0f ? 0 : 1;
#elif defined(PIDE_BREAK_STATE_IN_OUTLET)
    pide::OutletController<StateHeader> controller;
    return controller.step(0.0f) == 0.0f ? 0 : 1;
#elif defined(PIDE_BREAK_STALE_FORMAT)
    pide::Controller<StaleHeader> controller;
    std::array<float, 2> samples{};
    return controller.step(samples.data()) == 0.0f ? 0 : 1;
#else
    pide::Controller<StateHeader> state;
    pide::OutletController<OutletHeader> outlet;
    std::array<float, 2> samples{};
    return state.step(samples.data()) + outlet.step(1.0f) == 0.0f ? 0 : 1;
#endif
}
