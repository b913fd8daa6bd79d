// Target example: pide::Controller with the paper's case (i) gains in float on
// the Cortex-M4F, stepped over the host-generated sample sequence; every output
// is compared with the host's double computation (output_check.hpp, in the band
// of example_tolerance.hpp). Exit status 0 on success, 3 on any mismatch.
// PIDE_FORCE_FAIL perturbs one expected value to prove that a mismatch reaches ctest.
#include <array>
#include <cstddef>
#include <cstdio>

#include "example_tolerance.hpp"
#include "expected_outputs.hpp"
#include "output_check.hpp"
#include "pide/controller.hpp"
#include "pide_example_gains.hpp"
#include "sample_sequence.hpp"

namespace {
using Gains = PIDE_EXAMPLE_NAMESPACE::Gains;
using Controller = pide::Controller<Gains, float>;
Controller g_controller;  // .bss: histories and state
}  // namespace

int main() {
    const std::size_t steps_per_gap =
        static_cast<std::size_t>(1.0 / ((Gains::sensor_count - 1) * Gains::period_s) + 0.5);
    std::array<float, Gains::sensor_count> samples{};
    pide_example::OutputCheck check(pide_example::kAbsoluteTolerance, pide_example::kRelativeTolerance);
    for (std::size_t k = 0; k < pide_example::kSteps; ++k) {
        for (std::size_t j = 0; j < Gains::sensor_count; ++j)
            samples[j] = pide_example::sample<float>(j, k, Gains::sensor_count, steps_per_gap);
        const double u = static_cast<double>(g_controller.step(samples));
        double expected = static_cast<double>(pide_example::kExpected[k]);
#ifdef PIDE_FORCE_FAIL
        if (k == pide_example::kSteps / 2) expected += 1.0;
#endif
        check.add(k, u, expected, (g_controller.last_status().flags & pide::kSafeOutput) != 0);
    }
    std::printf("taps_per_step = %u\n", static_cast<unsigned>(Controller::kTapCount));
    std::printf(
        "controller_ram = %u bytes (histories %u bytes: %u history words, %u half jumps, mirror words of "
        "%u each ring)\n",
        static_cast<unsigned>(sizeof(Controller)),
        static_cast<unsigned>(Controller::kHistoryStorageWords * sizeof(float)),
        static_cast<unsigned>(Controller::kTapCount), static_cast<unsigned>(Controller::kJumpSlots),
        static_cast<unsigned>(pide::kRingMirrorWords));
    std::printf("controller_flash_tables = %u bytes (%s history sums)\n",
                static_cast<unsigned>(Controller::kTableBytes),
                Controller::kExponentialSums ? "exponential" : "direct");
    return check.finish(pide_example::kSteps, pide_example::kExpectedSafeSteps);
}
