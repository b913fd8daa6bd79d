// STM32F407 port of the controller (docs/porting.md): SysTick interrupts at
// the control period T, and each interrupt reads the samples, steps the
// controller and writes the input. The cortex-m4f build links this image and
// checks it (check_image.cmake); it does not run it.
//
//   main()           board_io::init() (clock, acquisition, actuator), cycle counter,
//                    SysTick every T, then sleeps between interrupts
//   SysTick_Handler  samples <- board_io::read_samples, U = controller.step(samples),
//                    board_io::write_input(U); keeps the bring-up figures below
//
// Bring-up figures (volatile, for a debugger): g_steps, g_step_cycles_max (DWT
// cycle counter around read + step + write) and g_missed_periods (SysTick
// was already pending again when a step finished: the step did not fit in T).
#include <array>
#include <cstddef>
#include <cstdint>

#include "board_io.hpp"
#include "pide/controller.hpp"
#include "pide_board.h"
#include "pide_example_gains.hpp"

namespace {
using Gains = PIDE_EXAMPLE_NAMESPACE::Gains;
using Controller = pide::Controller<Gains, float>;
Controller g_controller;                             // .bss: histories and state
std::array<float, Gains::sensor_count> g_samples{};  // u(y_j, t_k); the last is u(1, t_k)

// SysTick counts core clock cycles with a 24-bit reload: T must be a whole
// number of cycles (the gains assume T exactly) and fit the counter.
constexpr double kCyclesPerPeriod = board_io::kCoreClockHz * Gains::period_s;
constexpr std::uint32_t kSysTickReloadValue = static_cast<std::uint32_t>(kCyclesPerPeriod + 0.5) - 1u;
constexpr double kPeriodError = static_cast<double>(kSysTickReloadValue) + 1.0 - kCyclesPerPeriod;
static_assert(kCyclesPerPeriod >= 2.0 && kCyclesPerPeriod <= 16777216.0, "T does not fit SysTick's 24 bits");
static_assert(kPeriodError < 1e-6 * kCyclesPerPeriod && -kPeriodError < 1e-6 * kCyclesPerPeriod,
              "T is not a whole number of core clock cycles");

volatile std::uint32_t& reg(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }
constexpr std::uintptr_t kSysTickControl = 0xE000E010u, kSysTickReload = 0xE000E014u, kSysTickValue = 0xE000E018u;
constexpr std::uintptr_t kInterruptControlState = 0xE000ED04u;  // ICSR; bit 26: SysTick pending
constexpr std::uintptr_t kDebugMonitorControl = 0xE000EDFCu;    // DEMCR; bit 24: trace enable
constexpr std::uintptr_t kDwtControl = 0xE0001000u, kDwtCycleCount = 0xE0001004u;
constexpr std::uint32_t kSysTickPending = 1u << 26;
}  // namespace

volatile std::uint32_t g_steps = 0;
volatile std::uint32_t g_step_cycles_max = 0;
volatile std::uint32_t g_missed_periods = 0;

extern "C" void SysTick_Handler() {
    const std::uint32_t start = reg(kDwtCycleCount);
    board_io::read_samples(g_samples.data(), g_samples.size());
    board_io::write_input(g_controller.step(g_samples));
    const std::uint32_t cycles = reg(kDwtCycleCount) - start;
    if (cycles > g_step_cycles_max) g_step_cycles_max = cycles;
    if ((reg(kInterruptControlState) & kSysTickPending) != 0u) g_missed_periods = g_missed_periods + 1u;
    g_steps = g_steps + 1u;
}

int main() {
    board_io::init();
    reg(kDebugMonitorControl) = reg(kDebugMonitorControl) | (1u << 24);
    reg(kDwtCycleCount) = 0u;
    reg(kDwtControl) = reg(kDwtControl) | 1u;
    // After 5 consecutive bad outlet samples apply U = 0 until the outlet is good again.
    g_controller.set_fault_policy({5u, 0.0f});
    reg(kSysTickReload) = kSysTickReloadValue;
    reg(kSysTickValue) = 0u;
    reg(kSysTickControl) = 7u;  // enable, interrupt, core clock
    for (;;) __asm volatile("wfi");
}
