// What the STM32F407 example's control loop (main.cpp) needs from the board:
// the core clock, the samples of one period and the actuator. board_io.cpp
// is the part a port replaces with its own drivers (docs/porting.md).
#pragma once

#include <cstddef>

namespace board_io {

/// Core clock after init() [Hz]: the SysTick period is kCoreClockHz * T cycles.
inline constexpr double kCoreClockHz = 168e6;

/// Clock tree, sample acquisition and actuator output; called once from main().
void init();

/// samples[j] <- u(y_j, t_k) in plant units, j = 0..count-1 (the last is the
/// outlet u(1, t_k)); a sample that failed to convert may be NaN (the
/// controller keeps the sensor's last good value and flags the step).
void read_samples(float* samples, std::size_t count);

/// The input U for the coming period, in plant units, to the actuator.
void write_input(float input);

}  // namespace board_io
