// Must NOT compile unless PIDE_EXPECT_VALID is defined: a gains header with a
// stale format version (PIDE_BREAK_VERSION) or a table of the wrong size
// (PIDE_BREAK_SIZE), 1 - c_0 = 0 (PIDE_BREAK_IMPLICIT: trapezoid, T = 1/16,
// D1 = 2T, J(0,0) = 32, so c_0 = (1/2) T J(0,0) = 1 exactly) or more spatial
// intervals than the compile-time budget (PIDE_BREAK_BUDGET: 2000 sensors,
// R = 500) or an input delay below 1e-9 T (PIDE_BREAK_INPUT_DELAY: no input
// lag) is rejected by pide::Controller's static_asserts.
#include <array>
#include <cstddef>
#include <cstdint>

#include "pide/controller.hpp"
#include "synthetic_gains.hpp"

#if defined(PIDE_BREAK_VERSION)
// A stale header: written for the previous format.
PIDE_TEST_GAINS(checked, float, 0.1, 0.2, 0.01, 5, false, simpson_alt, 0.0, false, 0.0, 0.0,
                pide::kGainsFormatVersion - 1u)
#else
PIDE_TEST_GAINS(checked, float, 0.1, 0.2, 0.01, 5, false, simpson_alt, 0.0, false, 0.0, 0.0,
                pide::kGainsFormatVersion)
#endif

#if defined(PIDE_BREAK_SIZE)
struct BrokenGains : checked::Gains {
    static constexpr std::array<float, 3> j1{1.0f, 2.0f, 3.0f};  // 5 sensors need 5 values
};
using Tested = BrokenGains;
#elif defined(PIDE_BREAK_IMPLICIT)
PIDE_TEST_GAINS(singular, float, 0.125, 0.125, 0.0625, 5, false, trapezoid, 0.0, false, 0.0, 0.0,
                pide::kGainsFormatVersion)
struct BrokenGains : singular::Gains {
    static_assert(singular::input_lag_count == 3);
    static constexpr std::array<float, 3> j0{32.0f, 0.0f, 0.0f};
};
using Tested = BrokenGains;
#elif defined(PIDE_BREAK_BUDGET)
struct BrokenGains : checked::Gains {
    static constexpr std::size_t sensor_count = 2000;
    static constexpr std::size_t reconstruction_factor = 500;
    static constexpr std::size_t spatial_node_count = 1999 * 500 + 1;
    static constexpr std::array<float, spatial_node_count> j1{};
};
using Tested = BrokenGains;
#elif defined(PIDE_BREAK_INPUT_DELAY)
struct BrokenGains : checked::Gains {
    static constexpr double input_delay_s = 1e-14;
    static constexpr std::size_t input_lag_count = 1;
    static constexpr std::array<float, 1> j0{0.5f};
};
using Tested = BrokenGains;
#else
using Tested = checked::Gains;
#endif

int main() {
    pide::Controller<Tested> controller;
    std::array<float, Tested::sensor_count> samples{};
    return controller.step(samples) == 0.0f ? 0 : 1;
}
