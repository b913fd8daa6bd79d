// example_c_api_data.h from the C++ example's headers.
#include "example_c_api_data.h"

#include <cstddef>

#include "example_tolerance.hpp"
#include "expected_outputs.hpp"
#include "pide_example_gains.hpp"
#include "sample_sequence.hpp"

namespace {
using Gains = PIDE_EXAMPLE_NAMESPACE::Gains;
const std::size_t kStepsPerGap = static_cast<std::size_t>(1.0 / ((Gains::sensor_count - 1) * Gains::period_s) + 0.5);
}  // namespace

unsigned pide_example_step_count(void) { return static_cast<unsigned>(pide_example::kSteps); }

float pide_example_sample(unsigned j, unsigned k) {
    return pide_example::sample<float>(j, k, Gains::sensor_count, kStepsPerGap);
}

double pide_example_expected(unsigned k) { return static_cast<double>(pide_example::kExpected[k]); }

double pide_example_band(double expected) {
    return pide_example::kAbsoluteTolerance +
           pide_example::kRelativeTolerance * (expected < 0.0 ? -expected : expected);
}

unsigned pide_example_expected_safe_steps(void) { return static_cast<unsigned>(pide_example::kExpectedSafeSteps); }
