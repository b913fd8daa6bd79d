// The board side of the STM32F407 example (register addresses from RM0090).
// Replace it with the board's own drivers; the controller needs only the three
// functions of board_io.hpp.
//
//   init()          clock: HSI 16 MHz -> PLL (M 16, N 336, P 2, Q 7) = 168 MHz core,
//                   AHB 168, APB1 42, APB2 84 MHz, flash 5 wait states with caches
//                   and prefetch (regulator at its reset value, scale 1);
//                   actuator: DAC channel 1 on PA4
//   read_samples()  converts g_sensor_counts (12-bit readings, mid-scale = 0,
//                   kUnitsPerCount) that the board's acquisition fills (ADC with DMA,
//                   an external converter on SPI, ...): not part of this example
//   write_input()   DAC channel 1, mid-scale = 0, clipped to the 12-bit range
#include "board_io.hpp"

#include <cstdint>

#include "pide_example_gains.hpp"

namespace {
constexpr std::size_t kSensorCount = PIDE_EXAMPLE_NAMESPACE::Gains::sensor_count;
constexpr float kUnitsPerCount = 1.0f / 2048.0f;  // plant units per ADC count
constexpr float kCountsPerUnit = 2048.0f;         // DAC counts per plant unit
constexpr std::int32_t kMidScale = 2048;

volatile std::uint32_t& reg(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }

constexpr std::uintptr_t kRcc = 0x40023800u;
constexpr std::uintptr_t kRccControl = kRcc + 0x00u, kRccPllConfig = kRcc + 0x04u, kRccConfig = kRcc + 0x08u;
constexpr std::uintptr_t kRccAhb1Enable = kRcc + 0x30u, kRccApb1Enable = kRcc + 0x40u;
constexpr std::uintptr_t kFlashAccessControl = 0x40023C00u;
constexpr std::uintptr_t kGpioAMode = 0x40020000u;
constexpr std::uintptr_t kDacControl = 0x40007400u, kDacChannel1Right12 = 0x40007408u;

constexpr std::uint32_t kPllOn = 1u << 24, kPllReady = 1u << 25;
// PLLCFGR: bit 29 is reserved and set at reset; PLLSRC (bit 22) = 0 selects HSI.
constexpr std::uint32_t kPllConfig = (1u << 29) | (7u << 24) | (0u << 16) | (336u << 6) | 16u;
constexpr std::uint32_t kFlashFiveWaitStates = 5u, kFlashPrefetch = 1u << 8, kFlashCaches = (1u << 9) | (1u << 10);
constexpr std::uint32_t kApb1Over4 = 5u << 10, kApb2Over2 = 4u << 13;
constexpr std::uint32_t kSystemClockPll = 2u, kSystemClockMask = 3u;

void clock_init() {
    reg(kFlashAccessControl) = kFlashFiveWaitStates | kFlashPrefetch | kFlashCaches;
    while ((reg(kFlashAccessControl) & 7u) != kFlashFiveWaitStates) {}
    reg(kRccConfig) = kApb1Over4 | kApb2Over2;  // AHB /1, APB1 /4, APB2 /2, system clock still HSI
    reg(kRccPllConfig) = kPllConfig;
    reg(kRccControl) = reg(kRccControl) | kPllOn;
    while ((reg(kRccControl) & kPllReady) == 0u) {}
    reg(kRccConfig) = (reg(kRccConfig) & ~kSystemClockMask) | kSystemClockPll;
    while (((reg(kRccConfig) >> 2) & kSystemClockMask) != kSystemClockPll) {}
}

void actuator_init() {
    reg(kRccAhb1Enable) = reg(kRccAhb1Enable) | (1u << 0);   // GPIOA
    reg(kRccApb1Enable) = reg(kRccApb1Enable) | (1u << 29);  // DAC
    reg(kGpioAMode) = reg(kGpioAMode) | (3u << 8);           // PA4 analog
    reg(kDacControl) = reg(kDacControl) | (1u << 0);         // channel 1 on
}

// 12-bit readings of the sensors and the outlet, written by the board's acquisition.
volatile std::uint16_t g_sensor_counts[kSensorCount];
}  // namespace

namespace board_io {

void init() {
    clock_init();
    actuator_init();
}

void read_samples(float* samples, std::size_t count) {
    for (std::size_t j = 0; j < count && j < kSensorCount; ++j)
        samples[j] = static_cast<float>(static_cast<std::int32_t>(g_sensor_counts[j]) - kMidScale) * kUnitsPerCount;
}

void write_input(float input) {
    // step() never returns a non-finite input (pide/status.hpp): only the range is clipped.
    float counts = static_cast<float>(kMidScale) + input * kCountsPerUnit;
    counts = counts < 0.0f ? 0.0f : (counts > 4095.0f ? 4095.0f : counts);
    reg(kDacChannel1Right12) = static_cast<std::uint32_t>(counts + 0.5f);
}

}  // namespace board_io
