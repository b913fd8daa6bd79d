// Must NOT compile unless PIDE_EXPECT_VALID is defined: a gains header with a
// wrong format version (PIDE_BREAK_VERSION) or a table of the wrong size
// (PIDE_BREAK_SIZE) is rejected by pide::Controller's static_asserts.
#include <array>
#include <cstddef>
#include <cstdint>

#include "pide/controller.hpp"
#include "synthetic_gains.hpp"

#if defined(PIDE_BREAK_VERSION)
PIDE_TEST_GAINS(checked, float, 0.1, 0.2, 0.01, 5, false, simpson_alt, 0.0, false, 0.0, 0.0, 999u)
#else
PIDE_TEST_GAINS(checked, float, 0.1, 0.2, 0.01, 5, false, simpson_alt, 0.0, false, 0.0, 0.0,
                pide::kGainsFormatVersion)
#endif

#if defined(PIDE_BREAK_SIZE)
struct BrokenGains : checked::Gains {
    static constexpr std::array<float, 3> j1{1.0f, 2.0f, 3.0f};  // 5 sensors need 5 values
};
using Tested = BrokenGains;
#else
using Tested = checked::Gains;
#endif

int main() {
    pide::Controller<Tested> controller;
    std::array<float, 5> samples{};
    return controller.step(samples) == 0.0f ? 0 : 1;
}
