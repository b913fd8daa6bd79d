// The controller alone (no stdio of its own): step() and reset() are kept in
// the out-of-line functions pide_probe_step / pide_probe_reset, so that the
// size report can name the controller's code apart from the C library's.
// Steps over a few periods of samples read through a volatile and exits 0
// when every output is finite.
#include <array>
#include <cstddef>

#include "pide/controller.hpp"
#include "pide_example_gains.hpp"

namespace {
using Gains = PIDE_EXAMPLE_NAMESPACE::Gains;
pide::Controller<Gains, float> g_controller;
volatile float g_sample_source = 0.25f;
}  // namespace

[[gnu::noinline]] float pide_probe_step(const std::array<float, Gains::sensor_count>& samples) {
    return g_controller.step(samples);
}
[[gnu::noinline]] void pide_probe_reset() { g_controller.reset(); }

int main() {
    std::array<float, Gains::sensor_count> samples{};
    pide_probe_reset();
    int failures = 0;
    for (std::size_t k = 0; k < 3000; ++k) {
        for (std::size_t j = 0; j < samples.size(); ++j) samples[j] = g_sample_source * static_cast<float>(j % 7);
        failures += pide::is_finite(pide_probe_step(samples)) ? 0 : 1;
    }
    return failures;
}
