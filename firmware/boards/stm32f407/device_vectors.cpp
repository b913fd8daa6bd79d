// Device interrupt entries of the STM32F407 vector table: positions 0..81
// (RM0090, vectors 16..97), right after the start-up's core entries
// (section .pide_device_vectors, cortex_m.ld). The example enables no device
// interrupt, so every entry is pide_default_handler; a port that uses one
// puts its handler at the interrupt's position, e.g. [18] = ADC_IRQHandler.
#include <array>
#include <cstddef>

#include "pide_board.h"

namespace {
constexpr std::size_t kDeviceInterrupts = 82;

constexpr std::array<pide_handler, kDeviceInterrupts> device_vectors() {
    std::array<pide_handler, kDeviceInterrupts> entries{};
    for (std::size_t i = 0; i < entries.size(); ++i) entries[i] = pide_default_handler;
    return entries;
}

[[gnu::used, gnu::section(".pide_device_vectors")]] constexpr std::array<pide_handler, kDeviceInterrupts>
    kDeviceVectors = device_vectors();
}  // namespace
