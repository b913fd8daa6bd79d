// Must NOT compile when one of the PIDE_BREAK_* macros is defined: each breaks
// one rule of a header that gains_gen wrote (data/gains_checked.conf), and
// pide::Controller's static_asserts reject it:
//   PIDE_BREAK_VERSION      format_version of another gains_gen
//   PIDE_BREAK_SIZE         a j1 table shorter than spatial_node_count
//   PIDE_BREAK_IMPLICIT     1 - c_0 = 0 (data/gains_singular.conf: trapezoid,
//                           T = 1/16, D1 = 2T; with J(0,0) = 32 the lag-0 input
//                           coefficient c_0 = (1/2) T J(0,0) is 1 exactly)
//   PIDE_BREAK_BUDGET       more spatial intervals than the compile-time budget
//                           (2000 sensors, R = 500)
//   PIDE_BREAK_INPUT_DELAY  an input delay below 1e-9 T (no input lag), which
//                           gains_gen itself refuses to write
// Without any of them (the control build) it compiles with -Werror.
#include <array>
#include <cstddef>
#include <cstdint>

#include "gains_checked.hpp"
#include "pide/controller.hpp"

#if defined(PIDE_BREAK_VERSION)
struct BrokenGains : gains_checked::Gains {
    static constexpr std::uint32_t format_version = 999;
};
using Tested = BrokenGains;
#elif defined(PIDE_BREAK_SIZE)
struct BrokenGains : gains_checked::Gains {
    static_assert(gains_checked::spatial_node_count == 5);
    static constexpr std::array<float, 3> j1{1.0f, 2.0f, 3.0f};  // 5 sensors need 5 values
};
using Tested = BrokenGains;
#elif defined(PIDE_BREAK_IMPLICIT)
#include "gains_singular.hpp"
struct BrokenGains : gains_singular::Gains {
    static_assert(gains_singular::quadrature == pide::Quadrature::trapezoid);
    static_assert(gains_singular::period_s == 0.0625 && gains_singular::input_lag_count == 3);
    static constexpr std::array<float, 3> j0{32.0f, 0.0f, 0.0f};
};
using Tested = BrokenGains;
#elif defined(PIDE_BREAK_BUDGET)
struct BrokenGains : gains_checked::Gains {
    static constexpr std::size_t sensor_count = 2000;
    static constexpr std::size_t reconstruction_factor = 500;
    static constexpr std::size_t spatial_node_count = 1999 * 500 + 1;
    static constexpr std::array<float, spatial_node_count> j1{};
};
using Tested = BrokenGains;
#elif defined(PIDE_BREAK_INPUT_DELAY)
struct BrokenGains : gains_checked::Gains {
    static constexpr double input_delay_s = 1e-14;
    static constexpr std::size_t input_lag_count = 1;
    static constexpr std::array<float, 1> j0{0.5f};
};
using Tested = BrokenGains;
#else
using Tested = gains_checked::Gains;
#endif

int main() {
    pide::Controller<Tested> controller;
    std::array<float, Tested::sensor_count> samples{};
    return controller.step(samples) == 0.0f ? 0 : 1;
}
