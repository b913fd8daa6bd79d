// Instructions per controller step on the target, under QEMU with
// `-icount shift=0` (virtual time advances with each executed instruction).
// SysTick counts virtual time; a calibration loop of a known instruction count
// converts ticks to instructions. Prints `name = value unit` lines, and fails
// (exit 3) when steps with bad samples take a different number of instructions,
// or when, with saturation on (the same gains with lo/hi = -/+kClip), steps that
// clip take a different number from steps that do not. The outlet-feedback
// controller (pide::OutletController, configs/paper_case_i_outlet.conf at
// T = 0.001) is measured the same way, its step per tap next to the state
// controller's; it fails when that is above 2.0 instructions per tap or when its
// steps with bad outlet samples take a different number.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>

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
constexpr std::size_t kBatch = 1000;
std::uint32_t g_flags[kBatch];  // status flags of each step of a timed saturation batch
std::array<float, Gains::sensor_count> g_batch[kBatch];  // prepared samples of a timed batch
float g_outlet_batch[kBatch];                            // prepared outlet samples of a timed batch
std::array<float, Controller::kTapCount> g_plain_data{};  // RAM, like the histories

constexpr std::array<float, Controller::kTapCount> plain_coefficients() {
    std::array<float, Controller::kTapCount> c{};
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = static_cast<float>(i % 13) * 0.125f - 0.75f;
    return c;
}
constexpr std::array<float, Controller::kTapCount> kPlainCoefficients = plain_coefficients();  // flash, like the tables

volatile std::uint32_t& reg(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }
constexpr std::uintptr_t kSysTickControl = 0xE000E010u, kSysTickReload = 0xE000E014u, kSysTickValue = 0xE000E018u;

void systick_start() {
    reg(kSysTickReload) = 0x00FFFFFFu;
    reg(kSysTickValue) = 0u;
    reg(kSysTickControl) = 5u;  // enable, processor clock, no interrupt
}
std::uint32_t systick_now() { return reg(kSysTickValue); }
std::uint32_t ticks_between(std::uint32_t start, std::uint32_t end) { return (start - end) & 0x00FFFFFFu; }

// Exactly 2 instructions per iteration (subs, bne).
[[gnu::noinline]] void spin(std::uint32_t iterations) {
    __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(iterations) : : "cc");
}

// The plain C loop, for comparison with the controller's kernel (pide/dot_product.hpp).
[[gnu::noipa]] float plain_dot(const float* a, const float* b, std::size_t n) {
    float s = 0.0f;
    for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
    return s;
}
}  // namespace

int main() {
    systick_start();
    constexpr std::uint32_t kSpin = 1000000u;
    std::uint32_t t0 = systick_now();
    spin(kSpin);
    std::uint32_t t1 = systick_now();
    const double instructions_per_tick = 2.0 * kSpin / static_cast<double>(ticks_between(t0, t1));

    std::array<float, Gains::sensor_count> samples{};
    constexpr std::size_t kWarmup = 3100, kMeasured = 200;
    const std::size_t steps_per_gap = static_cast<std::size_t>(1.0 / ((Gains::sensor_count - 1) * Gains::period_s) + 0.5);
    std::uint32_t ticks = 0;
    float sink = 0.0f;
    for (std::size_t k = 0; k < kWarmup + kMeasured; ++k) {
        for (std::size_t j = 0; j < Gains::sensor_count; ++j)
            samples[j] = pide_example::sample<float>(j, k + 100, Gains::sensor_count, steps_per_gap);
        const std::uint32_t start = systick_now();
        const float u = g_controller.step(samples);
        __asm volatile("" : : "t"(u) : "memory");
        const std::uint32_t end = systick_now();
        sink += u;
        if (k >= kWarmup) ticks += ticks_between(start, end);
    }
    std::uint32_t plain_ticks = 0;
    for (std::size_t r = 0; r < kMeasured; ++r) {
        const std::uint32_t start = systick_now();
        const float d = plain_dot(kPlainCoefficients.data(), g_plain_data.data(), Controller::kTapCount);
        __asm volatile("" : : "t"(d) : "memory");
        const std::uint32_t end = systick_now();
        sink += d;
        plain_ticks += ticks_between(start, end);
    }
    // Constant time: the same steps after reset(), once with clean samples and
    // once with NaN/inf in sensors and outlet (including a safe-output run),
    // samples prepared beforehand and the whole batch timed as one interval.
    auto batch_ticks = [&](bool with_bad_samples) {
        for (std::size_t k = 0; k < kBatch; ++k) {
            for (std::size_t j = 0; j < Gains::sensor_count; ++j)
                g_batch[k][j] = pide_example::sample<float>(j, k + 100, Gains::sensor_count, steps_per_gap);
            if (with_bad_samples && k % 3 == 1) {
                g_batch[k][k % (Gains::sensor_count - 1)] = std::numeric_limits<float>::quiet_NaN();
                g_batch[k][Gains::sensor_count - 1] = std::numeric_limits<float>::infinity();
            }
        }
        g_controller.reset();
        const std::uint32_t start = systick_now();
        for (std::size_t k = 0; k < kBatch; ++k) {
            const float u = g_controller.step(g_batch[k]);
            __asm volatile("" : : "t"(u) : "memory");
        }
        const std::uint32_t end = systick_now();
        sink += g_controller.last_applied();
        return ticks_between(start, end);
    };
    // Saturating configuration: one batch that never clips, one that clips.
    auto saturating_batch = [&](float scale, std::uint32_t& clipped_steps) {
        for (std::size_t k = 0; k < kBatch; ++k)
            for (std::size_t j = 0; j < Gains::sensor_count; ++j)
                g_batch[k][j] = scale * pide_example::sample<float>(j, k + 100, Gains::sensor_count, steps_per_gap);
        g_saturating.reset();
        const std::uint32_t start = systick_now();
        for (std::size_t k = 0; k < kBatch; ++k) {
            const float u = g_saturating.step(g_batch[k]);
            __asm volatile("" : : "t"(u) : "memory");
            g_flags[k] = g_saturating.last_status().flags;
        }
        const std::uint32_t end = systick_now();
        clipped_steps = 0;
        for (std::uint32_t flags : g_flags) clipped_steps += (flags & pide::kSaturated) != 0 ? 1u : 0u;
        sink += g_saturating.last_applied();
        return ticks_between(start, end);
    };
    std::uint32_t inside_clipped = 0, outside_clipped = 0;
    const std::uint32_t inside_ticks = saturating_batch(1e-6f, inside_clipped);
    const std::uint32_t outside_ticks = saturating_batch(1e3f, outside_clipped);
    const double saturation_delta =
        instructions_per_tick * (static_cast<double>(outside_ticks) - static_cast<double>(inside_ticks)) / kBatch;

    const std::uint32_t clean_ticks = batch_ticks(false);
    const std::uint32_t bad_ticks = batch_ticks(true);
    const double bad_sample_delta =
        instructions_per_tick * (static_cast<double>(bad_ticks) - static_cast<double>(clean_ticks)) / kBatch;

    // The outlet controller: steps past the length of its rings, then the same
    // constant-time check with NaN/inf outlet samples (safe-output runs included).
    std::uint32_t outlet_ticks = 0;
    constexpr std::size_t kOutletWarmup = 2 * OutletController::kTapCount;
    for (std::size_t k = 0; k < kOutletWarmup + kMeasured; ++k) {
        const float y = pide_example::outlet_sample<float>(k + 100);
        const std::uint32_t start = systick_now();
        const float u = g_outlet_controller.step(y);
        __asm volatile("" : : "t"(u) : "memory");
        const std::uint32_t end = systick_now();
        sink += u;
        if (k >= kOutletWarmup) outlet_ticks += ticks_between(start, end);
    }
    auto outlet_batch_ticks = [&](bool with_bad_samples) {
        for (std::size_t k = 0; k < kBatch; ++k) {
            g_outlet_batch[k] = pide_example::outlet_sample<float>(k + 100);
            if (with_bad_samples && k % 3 == 1) g_outlet_batch[k] = std::numeric_limits<float>::quiet_NaN();
            if (with_bad_samples && k >= 500 && k < 520) g_outlet_batch[k] = std::numeric_limits<float>::infinity();
        }
        g_outlet_controller.reset();
        const std::uint32_t start = systick_now();
        for (std::size_t k = 0; k < kBatch; ++k) {
            const float u = g_outlet_controller.step(g_outlet_batch[k]);
            __asm volatile("" : : "t"(u) : "memory");
        }
        const std::uint32_t end = systick_now();
        sink += g_outlet_controller.last_applied();
        return ticks_between(start, end);
    };
    const std::uint32_t outlet_clean_ticks = outlet_batch_ticks(false);
    const std::uint32_t outlet_bad_ticks = outlet_batch_ticks(true);
    const double outlet_bad_sample_delta =
        instructions_per_tick * (static_cast<double>(outlet_bad_ticks) - static_cast<double>(outlet_clean_ticks)) /
        kBatch;
    const double outlet_per_step = instructions_per_tick * outlet_ticks / kMeasured;
    const double outlet_taps = static_cast<double>(OutletController::kTapCount);

    const double per_step = instructions_per_tick * ticks / kMeasured;
    const double per_dot = instructions_per_tick * plain_ticks / kMeasured;
    const double taps = static_cast<double>(Controller::kTapCount);
    std::printf("target_instructions_per_tick = %.3f insn\n", instructions_per_tick);
    std::printf("target_taps_per_step = %u taps\n", static_cast<unsigned>(Controller::kTapCount));
    std::printf("target_multiply_adds_per_step = %u taps (each ring rounded up to blocks of 8)\n",
                static_cast<unsigned>(Controller::kMultiplyAddCount));
    std::printf("target_step = %.0f insn\n", per_step);
    std::printf("target_step_per_tap = %.3f insn/tap\n", per_step / taps);
    std::printf("target_plain_dot_per_tap = %.3f insn/tap\n", per_dot / taps);
    std::printf("target_step_over_plain_dot = %.3f ratio\n", per_step / per_dot);
    std::printf("target_bad_sample_step_delta = %.3f insn\n", bad_sample_delta);
    std::printf("target_saturating_step = %.0f insn\n", instructions_per_tick * outside_ticks / kBatch);
    std::printf("target_saturation_clipped_steps = %u of %u (inside: %u)\n", static_cast<unsigned>(outside_clipped),
                static_cast<unsigned>(kBatch), static_cast<unsigned>(inside_clipped));
    std::printf("target_saturation_step_delta = %.3f insn\n", saturation_delta);
    std::printf("target_outlet_taps_per_step = %u taps (k_y %u + k_u %u - 1)\n",
                static_cast<unsigned>(OutletController::kTapCount),
                static_cast<unsigned>(OutletGains::outlet_filter_count),
                static_cast<unsigned>(OutletGains::input_filter_count));
    std::printf("target_outlet_multiply_adds_per_step = %u taps (each ring rounded up to blocks of 8)\n",
                static_cast<unsigned>(OutletController::kMultiplyAddCount));
    std::printf("target_outlet_step = %.0f insn\n", outlet_per_step);
    std::printf("target_outlet_step_per_tap = %.3f insn/tap (goal <= %.1f)\n", outlet_per_step / outlet_taps,
                kOutletInstructionsPerTapGoal);
    std::printf("target_outlet_over_state_per_tap = %.3f ratio\n", (outlet_per_step / outlet_taps) / (per_step / taps));
    std::printf("target_outlet_bad_sample_step_delta = %.3f insn\n", outlet_bad_sample_delta);
    std::printf("target_outlet_controller_ram = %u bytes (%u history words)\n",
                static_cast<unsigned>(sizeof(OutletController)), static_cast<unsigned>(OutletController::kTapCount));
    // One SysTick tick (~40 instructions) over the batch is 0.04 instructions per step.
    if (bad_sample_delta > 0.1 || bad_sample_delta < -0.1) {
        std::printf("FAIL: steps with bad samples take a different instruction count\n");
        return 3;
    }
    if (inside_clipped != 0 || outside_clipped < kBatch / 2) {
        std::printf("FAIL: the saturation batches do not stay inside / go outside the limits\n");
        return 3;
    }
    if (saturation_delta > 0.1 || saturation_delta < -0.1) {
        std::printf("FAIL: saturating and non-saturating steps take a different instruction count\n");
        return 3;
    }
    if (outlet_bad_sample_delta > 0.1 || outlet_bad_sample_delta < -0.1) {
        std::printf("FAIL: outlet steps with bad samples take a different instruction count\n");
        return 3;
    }
    if (outlet_per_step / outlet_taps > kOutletInstructionsPerTapGoal) {
        std::printf("FAIL: the outlet step takes more than %.1f instructions per tap\n", kOutletInstructionsPerTapGoal);
        return 3;
    }
    return sink == sink ? 0 : 1;
}
