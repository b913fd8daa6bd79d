// Instructions per controller step on the target, under QEMU with
// `-icount shift=7`: every step is counted exactly on its own
// (instruction_counter.hpp). Prints `name = value unit` lines.
//
// The state controller (paper case (i), T = 0.001, 101 sensors) runs from
// reset() for more steps than its longest ring (the jump ring), so that every
// ring head is passed: clean samples, samples with NaN/inf in sensors and
// outlet (a safe-output run included), clean samples after a preload() with a
// continuous past (PastInput::continuous: the first steps drop the past's half
// jumps), and, with saturation on (the same gains with lo/hi = -/+kClip),
// samples that never clip and samples that clip. The outlet-feedback
// controller (configs/paper_case_i_outlet.conf) runs the same way, clean, with
// NaN/inf outlet samples and after a continuous preload. The bench fails (exit 3) when
//   - two steps after the state controller's first take different counts
//     (the first primes the older sensor rows), or two outlet steps do;
//   - a run with bad samples, a preloaded run, or a saturated run differs
//     from the clean run in any step's count;
//   - the outlet step takes more than 2.0 instructions per tap.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "instruction_counter.hpp"
#include "pide/controller.hpp"
#include "pide/outlet_controller.hpp"
#include "pide_example_gains.hpp"
#include "pide_example_outlet_gains.hpp"
#include "sample_sequence.hpp"

namespace {
using Gains = PIDE_EXAMPLE_NAMESPACE::Gains;
using Controller = pide::Controller<Gains, float>;
Controller g_controller;

// The example's gains with saturation on: samples scaled by 1e-6 keep |U| far
// inside [-kClip, kClip], samples scaled by 1e3 push it outside.
constexpr double kClip = 1e-3;
struct SaturatingGains : Gains {
    static constexpr bool saturation_enabled = true;
    static constexpr double saturation_lo = -kClip;
    static constexpr double saturation_hi = kClip;
};
using SaturatingController = pide::Controller<SaturatingGains, float>;
SaturatingController g_saturating;
using OutletGains = PIDE_EXAMPLE_OUTLET_NAMESPACE::Gains;
using OutletController = pide::OutletController<OutletGains, float>;
OutletController g_outlet_controller;
constexpr double kOutletInstructionsPerTapGoal = 2.0;
std::array<float, Controller::kTapCount> g_plain_data{};  // RAM, like the histories

constexpr std::size_t longest(std::size_t a, std::size_t b) { return a > b ? a : b; }
/// Steps of a run: every head of every ring, and 100 more.
constexpr std::size_t kStateSteps =
    longest(longest(Controller::kShape.spatial.history_rows, Controller::kOutletTapCount),
            longest(Controller::kInputTapCount, Controller::kJumpSlots)) +
    100;
constexpr std::size_t kOutletSteps = longest(OutletController::kOutletTapCount, OutletController::kInputTapCount) + 100;

constexpr std::array<float, Controller::kTapCount> plain_coefficients() {
    std::array<float, Controller::kTapCount> c{};
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = static_cast<float>(i % 13) * 0.125f - 0.75f;
    return c;
}
constexpr std::array<float, Controller::kTapCount> kPlainCoefficients = plain_coefficients();  // flash, like the tables

// The plain C loop, for comparison with the controller's kernel (pide/dot_product.hpp).
[[gnu::noipa]] float plain_dot(const float* a, const float* b, std::size_t n) {
    float s = 0.0f;
    for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
    return s;
}

/// The counts of one run: step 0 apart, then min, max and sum over the later steps.
struct StepCounts {
    std::uint32_t first = 0, min = 0xFFFFFFFFu, max = 0;
    std::uint64_t later_total = 0;
    std::size_t later_steps = 0;
    std::uint32_t clipped_steps = 0;
    void add(std::size_t k, std::uint32_t count) {
        if (k == 0) {
            first = count;
            return;
        }
        min = count < min ? count : min;
        max = count > max ? count : max;
        later_total += count;
        ++later_steps;
    }
    double mean() const { return static_cast<double>(later_total) / static_cast<double>(later_steps); }
    bool constant() const { return later_steps > 0 && min == max; }
    bool same_as(const StepCounts& o) const { return first == o.first && min == o.min && max == o.max; }
};

float g_sink = 0.0f;

std::size_t steps_per_gap() {
    return static_cast<std::size_t>(1.0 / ((Gains::sensor_count - 1) * Gains::period_s) + 0.5);
}
/// Sensor j's sample at step k, times scale; with bad samples, NaN on one sensor and inf on
/// the outlet every third step.
float state_sample(std::size_t k, std::size_t j, float scale, bool with_bad) {
    if (with_bad && k % 3 == 1 && j == k % (Gains::sensor_count - 1)) return std::numeric_limits<float>::quiet_NaN();
    if (with_bad && k % 3 == 1 && j == Gains::sensor_count - 1) return std::numeric_limits<float>::infinity();
    return scale * pide_example::sample<float>(j, k + 100, Gains::sensor_count, steps_per_gap());
}
/// The outlet sample at step k; with bad samples, inf from step 500 to 519 (a safe-output
/// run) and NaN every third step.
float outlet_sample(std::size_t k, bool with_bad) {
    if (with_bad && k >= 500 && k < 520) return std::numeric_limits<float>::infinity();
    if (with_bad && k % 3 == 1) return std::numeric_limits<float>::quiet_NaN();
    return pide_example::outlet_sample<float>(k + 100);
}

/// A past input for preload(): U(t_0 - l T).
float past_input(std::size_t lag) { return 1e-3f * static_cast<float>(lag % 7) - 3e-3f; }
float no_past_outlet(std::size_t) { return 0.0f; }

/// Steps a state controller from reset(), and a preload() with a continuous past when asked.
/// One instantiation per controller type, so that the runs compared time the same code.
template <class C>
StepCounts state_run(C& controller, const pide_target::InstructionCounter& counter, float scale, bool with_bad,
                     bool continuous_past = false) {
    StepCounts counts;
    std::array<float, Gains::sensor_count> row{};
    controller.reset();
    if (continuous_past) controller.preload(past_input, no_past_outlet, pide::PastInput::continuous);
    for (std::size_t k = 0; k < kStateSteps; ++k) {
        for (std::size_t j = 0; j < Gains::sensor_count; ++j) row[j] = state_sample(k, j, scale, with_bad);
        float u = 0.0f;
        counts.add(k, counter.instructions([&] { u = controller.step(row); }));
        counts.clipped_steps += (controller.last_status().flags & pide::kSaturated) != 0 ? 1u : 0u;
        g_sink += u;
    }
    return counts;
}

StepCounts outlet_run(const pide_target::InstructionCounter& counter, bool with_bad, bool continuous_past = false) {
    StepCounts counts;
    g_outlet_controller.reset();
    if (continuous_past) g_outlet_controller.preload(past_input, no_past_outlet, pide::PastInput::continuous);
    for (std::size_t k = 0; k < kOutletSteps; ++k) {
        const float y = outlet_sample(k, with_bad);
        float u = 0.0f;
        counts.add(k, counter.instructions([&] { u = g_outlet_controller.step(y); }));
        g_sink += u;
    }
    return counts;
}

void print_counts(const char* name, const StepCounts& c) {
    std::printf("%s_first_step = %u insn\n", name, static_cast<unsigned>(c.first));
    std::printf("%s_step_min = %u insn\n", name, static_cast<unsigned>(c.min));
    std::printf("%s_step_max = %u insn\n", name, static_cast<unsigned>(c.max));
    std::printf("%s_step_mean = %.1f insn (steps 1..%u)\n", name, c.mean(), static_cast<unsigned>(c.later_steps));
}

/// Every run the bench reports, and the plain dot product over the same taps.
struct Runs {
    StepCounts state, state_bad, state_preloaded, inside, outside;
    StepCounts outlet, outlet_bad, outlet_preloaded;
    std::uint32_t plain = 0;
    double state_step() const { return static_cast<double>(state.max); }
    double outlet_step() const { return static_cast<double>(outlet.max); }
};

Runs measure(const pide_target::InstructionCounter& counter) {
    Runs r;
    r.state = state_run(g_controller, counter, 1.0f, false);
    r.state_bad = state_run(g_controller, counter, 1.0f, true);
    r.state_preloaded = state_run(g_controller, counter, 1.0f, false, true);
    r.inside = state_run(g_saturating, counter, 1e-6f, false);
    r.outside = state_run(g_saturating, counter, 1e3f, false);
    float dot_result = 0.0f;
    r.plain = counter.instructions(
        [&] { dot_result = plain_dot(kPlainCoefficients.data(), g_plain_data.data(), Controller::kTapCount); });
    g_sink += dot_result;
    r.outlet = outlet_run(counter, false);
    r.outlet_bad = outlet_run(counter, true);
    r.outlet_preloaded = outlet_run(counter, false, true);
    return r;
}

void print_same_counts(const char* name, const StepCounts& run, const StepCounts& reference) {
    std::printf("%s_same_counts = %d (first %u, later %u..%u)\n", name, run.same_as(reference) ? 1 : 0,
                static_cast<unsigned>(run.first), static_cast<unsigned>(run.min), static_cast<unsigned>(run.max));
}

void print_state(const Runs& r) {
    const double taps = static_cast<double>(Controller::kTapCount);
    std::printf("target_taps_per_step = %u taps\n", static_cast<unsigned>(Controller::kTapCount));
    std::printf("target_multiply_adds_per_step = %u taps (each ring rounded up to blocks of 8)\n",
                static_cast<unsigned>(Controller::kMultiplyAddCount));
    print_counts("target", r.state);
    std::printf("target_step = %.0f insn (every step after the first)\n", r.state_step());
    std::printf("target_step_per_tap = %.3f insn/tap\n", r.state_step() / taps);
    std::printf("target_plain_dot_per_tap = %.3f insn/tap\n", static_cast<double>(r.plain) / taps);
    std::printf("target_step_over_plain_dot = %.3f ratio\n", r.state_step() / static_cast<double>(r.plain));
    print_same_counts("target_bad_samples", r.state_bad, r.state);
    print_same_counts("target_continuous_preload", r.state_preloaded, r.state);
    std::printf("target_saturating_step = %u insn (first %u)\n", static_cast<unsigned>(r.outside.max),
                static_cast<unsigned>(r.outside.first));
    std::printf("target_saturation_clipped_steps = %u of %u (inside: %u)\n",
                static_cast<unsigned>(r.outside.clipped_steps), static_cast<unsigned>(kStateSteps),
                static_cast<unsigned>(r.inside.clipped_steps));
    std::printf("target_saturation_same_counts = %d (inside %u..%u, outside %u..%u)\n",
                r.inside.same_as(r.outside) ? 1 : 0, static_cast<unsigned>(r.inside.min),
                static_cast<unsigned>(r.inside.max), static_cast<unsigned>(r.outside.min),
                static_cast<unsigned>(r.outside.max));
}

void print_outlet(const Runs& r) {
    const double outlet_taps = static_cast<double>(OutletController::kTapCount);
    std::printf("target_outlet_taps_per_step = %u taps (k_y %u + k_u %u - 1)\n",
                static_cast<unsigned>(OutletController::kTapCount),
                static_cast<unsigned>(OutletGains::outlet_filter_count),
                static_cast<unsigned>(OutletGains::input_filter_count));
    std::printf("target_outlet_multiply_adds_per_step = %u taps (each ring rounded up to blocks of 8)\n",
                static_cast<unsigned>(OutletController::kMultiplyAddCount));
    print_counts("target_outlet", r.outlet);
    std::printf("target_outlet_step = %.0f insn (every step)\n", r.outlet_step());
    std::printf("target_outlet_step_per_tap = %.3f insn/tap (goal <= %.1f)\n", r.outlet_step() / outlet_taps,
                kOutletInstructionsPerTapGoal);
    std::printf("target_outlet_over_state_per_tap = %.3f ratio\n",
                (r.outlet_step() / outlet_taps) / (r.state_step() / static_cast<double>(Controller::kTapCount)));
    print_same_counts("target_outlet_bad_samples", r.outlet_bad, r.outlet);
    print_same_counts("target_outlet_continuous_preload", r.outlet_preloaded, r.outlet);
    std::printf("target_outlet_controller_ram = %u bytes (%u history words)\n",
                static_cast<unsigned>(sizeof(OutletController)), static_cast<unsigned>(OutletController::kTapCount));
}

/// The first broken promise, or nullptr.
const char* failure(const Runs& r) {
    if (!r.state.constant()) return "the state steps after the first take different instruction counts";
    if (!r.outlet.constant() || r.outlet.first != r.outlet.min)
        return "the outlet steps take different instruction counts";
    if (!r.state_bad.same_as(r.state)) return "steps with bad samples take a different instruction count";
    if (!r.state_preloaded.same_as(r.state) || !r.outlet_preloaded.same_as(r.outlet))
        return "steps after a preload with a continuous past take a different instruction count";
    if (r.inside.clipped_steps != 0 || r.outside.clipped_steps < kStateSteps / 2)
        return "the saturation runs do not stay inside / go outside the limits";
    if (!r.inside.same_as(r.outside)) return "saturating and non-saturating steps take a different instruction count";
    if (!r.outlet_bad.same_as(r.outlet)) return "outlet steps with bad samples take a different instruction count";
    if (r.outlet_step() / static_cast<double>(OutletController::kTapCount) > kOutletInstructionsPerTapGoal)
        return "the outlet step takes more instructions per tap than its goal";
    return nullptr;
}
}  // namespace

int main() {
    const pide_target::InstructionCounter counter;
    const Runs runs = measure(counter);
    std::printf("target_ticks_per_instruction = %.3f ticks\n", counter.ticks_per_instruction());
    print_state(runs);
    print_outlet(runs);
    if (!(counter.ticks_per_instruction() > 2.0)) {
        std::printf("FAIL: %.3f ticks per instruction: the counts are not exact (run with -icount shift=7)\n",
                    counter.ticks_per_instruction());
        return 3;
    }
    if (const char* broken = failure(runs)) {
        std::printf("FAIL: %s\n", broken);
        return 3;
    }
    return g_sink == g_sink ? 0 : 1;
}
