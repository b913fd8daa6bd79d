// Exact instruction counts of a piece of code on QEMU's Cortex-M4F boards
// (mps2-an386), for the PIL image (pil_main.cpp) and the target bench
// (bench_instructions.cpp).
//
// With QEMU -icount shift=S each instruction advances the virtual clock by
// 2^S ns; SysTick (processor clock, 25 MHz on mps2-an386) counts it. A
// calibration loop of a known instruction count gives ticks per instruction r,
// an empty interval the cost c of the two counter reads, and code that took t
// ticks ran round(t / r) - c instructions: exact when r > 2 (S >= 7: r = 3.2),
// to within 1 / r otherwise. SysTick has 24 bits: one interval must stay under
// 2^24 / r instructions (5.2 million at S = 7).
#pragma once

#include <cmath>
#include <cstdint>

namespace pide_target {

inline volatile std::uint32_t& mmio(std::uintptr_t address) {
    return *reinterpret_cast<volatile std::uint32_t*>(address);
}

/// Exactly 2 instructions per iteration (subs, bne).
[[gnu::noinline]] inline void spin(std::uint32_t iterations) {
    __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(iterations) : : "cc");
}

class InstructionCounter {
public:
    InstructionCounter() {
        mmio(kSysTickReload) = 0x00FFFFFFu;
        mmio(kSysTickValue) = 0u;
        mmio(kSysTickControl) = 5u;  // enable, processor clock, no interrupt
        constexpr std::uint32_t kSpin = 1000000u;
        const std::uint32_t start = now();
        spin(kSpin);
        const std::uint32_t end = now();
        ticks_per_instruction_ = static_cast<double>(between(start, end)) / (2.0 * kSpin);
        overhead_ = 0;
        overhead_ = instructions([] {});
    }
    double ticks_per_instruction() const { return ticks_per_instruction_; }
    /// Runs f and returns the instructions it took.
    template <class F>
    std::uint32_t instructions(F&& f) const {
        const std::uint32_t start = now();
        f();
        __asm volatile("" : : : "memory");
        const std::uint32_t end = now();
        if (!(ticks_per_instruction_ > 0.0)) return 0;
        const double count = std::round(static_cast<double>(between(start, end)) / ticks_per_instruction_);
        const auto whole = static_cast<std::uint32_t>(count);
        return whole > overhead_ ? whole - overhead_ : 0u;
    }

private:
    static constexpr std::uintptr_t kSysTickControl = 0xE000E010u, kSysTickReload = 0xE000E014u,
                                    kSysTickValue = 0xE000E018u;
    static std::uint32_t now() { return mmio(kSysTickValue); }
    static std::uint32_t between(std::uint32_t start, std::uint32_t end) { return (start - end) & 0x00FFFFFFu; }
    double ticks_per_instruction_ = 0.0;
    std::uint32_t overhead_ = 0;
};

}  // namespace pide_target
