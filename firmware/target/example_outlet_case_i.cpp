// Target example: pide::OutletController with the paper's case (i) outlet
// gains (configs/paper_case_i_outlet.conf, T = 0.001) in float on the
// Cortex-M4F, stepped over the outlet column of the sample sequence (with its
// NaN runs); every output is compared with the host's double computation
// (output_check.hpp, in the band of example_tolerance.hpp). It also checks the
// object's RAM against its history words w (the taps L_y + L_u - 1) and the
// state s of the exponential history sums (history_sums = exponential, in bytes):
//
//     sizeof(OutletController) <= 1.1 * 4 w + 64 + s bytes
//
// Exit status 0 on success, 3 on any mismatch or a larger object.
// PIDE_FORCE_FAIL perturbs one expected value to prove that a mismatch reaches ctest.
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "example_tolerance.hpp"
#include "expected_outlet_outputs.hpp"
#include "output_check.hpp"
#include "pide/outlet_controller.hpp"
#include "pide_example_outlet_gains.hpp"
#include "sample_sequence.hpp"

namespace {
using Gains = PIDE_EXAMPLE_OUTLET_NAMESPACE::Gains;
using Controller = pide::OutletController<Gains, float>;
Controller g_controller;  // .bss: histories and state

constexpr std::size_t kHistoryBytes = Controller::kTapCount * sizeof(float);
constexpr std::size_t kSumStateBytes =
    (Controller::OutletSums::kCounts.state_words + Controller::InputSums::kCounts.state_words) * sizeof(float) +
    pide::kSegmentPhaseWords * (Controller::OutletSums::kCounts.segments + Controller::InputSums::kCounts.segments) *
        sizeof(std::uint32_t);
constexpr std::size_t kRamBound = kHistoryBytes + kHistoryBytes / 10 + 64 + kSumStateBytes;
}  // namespace

int main() {
    pide_example::OutputCheck check(pide_example::kOutletAbsoluteTolerance, pide_example::kOutletRelativeTolerance);
    for (std::size_t k = 0; k < pide_example::kSteps; ++k) {
        const double u = static_cast<double>(g_controller.step(pide_example::outlet_sample<float>(k)));
        double expected = static_cast<double>(pide_example::kExpected[k]);
#ifdef PIDE_FORCE_FAIL
        if (k == pide_example::kSteps / 2) expected *= 1.0 + 1e-3;
#endif
        check.add(k, u, expected, (g_controller.last_status().flags & pide::kSafeOutput) != 0);
    }
    std::printf("outlet_taps_per_step = %u (k_y %u + k_u %u - 1)\n", static_cast<unsigned>(Controller::kTapCount),
                static_cast<unsigned>(Gains::outlet_filter_count), static_cast<unsigned>(Gains::input_filter_count));
    std::printf("outlet_history_words = %u words\n", static_cast<unsigned>(Controller::kTapCount));
    std::printf(
        "outlet_controller_ram = %u bytes (bound 1.1 x %u + 64 + %u history-sum state = %u bytes; rings %u "
        "words incl. 3 x %u mirror words)\n",
        static_cast<unsigned>(sizeof(Controller)), static_cast<unsigned>(kHistoryBytes),
        static_cast<unsigned>(kSumStateBytes), static_cast<unsigned>(kRamBound),
        static_cast<unsigned>(Controller::kHistoryStorageWords), static_cast<unsigned>(pide::kRingMirrorWords));
    std::printf("outlet_controller_flash_tables = %u bytes (%s history sums)\n",
                static_cast<unsigned>(Controller::kTableBytes),
                Controller::kExponentialSums ? "exponential" : "direct");
    if (sizeof(Controller) > kRamBound)
        check.fail("the controller object is larger than 1.1 x its history bytes + 64 + the history sums' state");
    return check.finish(pide_example::kSteps, pide_example::kExpectedSafeSteps);
}
