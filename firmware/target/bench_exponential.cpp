// Instructions per step of the exponential-sum history sums (pide/exponential_history.hpp)
// against the direct FIR of the same taps (pide/history_ring.hpp), under QEMU
// with `-icount shift=0`, every step timed on its own. The shape is that of
// paper case (i) at T = 1 ms: an outlet ring of 2004 slots with two segments
// (7 poles each, split at lag 1000) and an input ring of 1002 slots with one
// segment (9 poles), a few direct taps each. Prints `name = value unit`
// lines (min, max and mean per step for both) and fails (exit 3) when two
// exponential steps differ by more than the timer's resolution (one SysTick
// tick, printed as timer_resolution).
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include <iterator>

#include "direct_blocks.hpp"
#include "pide/dot_product.hpp"
#include "pide/exponential_history.hpp"
#include "pide/history_ring.hpp"

namespace {

constexpr std::size_t kOutletSlots = 2004, kInputSlots = 1002;

constexpr pide::ExponentialSegment kOutletSegments[] = {{2, 997, 50, 3, 2}, {1000, 1001, 48, 3, 2}};
constexpr pide::ExponentialSegment kInputSegments[] = {{2, 997, 50, 3, 3}};
constexpr pide::RealMode<float> kOutletReal[] = {pide::make_real_mode<float>(1.0, 0.9e-3, kOutletSegments[0]),
                                                 pide::make_real_mode<float>(0.997, -0.4e-3, kOutletSegments[0]),
                                                 pide::make_real_mode<float>(0.97, 0.3e-3, kOutletSegments[0]),
                                                 pide::make_real_mode<float>(1.0, 1.2e-3, kOutletSegments[1]),
                                                 pide::make_real_mode<float>(1.008, -0.01e-6, kOutletSegments[1]),
                                                 pide::make_real_mode<float>(0.99, 0.5e-3, kOutletSegments[1])};
constexpr pide::PairMode<float> kOutletPairs[] = {
    pide::make_pair_mode<float>({1.0159, 0.0041}, {1e-11, -2e-11}, kOutletSegments[0]),
    pide::make_pair_mode<float>({0.9949, 0.0119}, {0.2e-3, 0.1e-3}, kOutletSegments[0]),
    pide::make_pair_mode<float>({1.0119, 0.0061}, {3e-9, 1e-9}, kOutletSegments[1]),
    pide::make_pair_mode<float>({0.9978, 0.0200}, {-0.3e-3, 0.2e-3}, kOutletSegments[1])};
constexpr pide::RealMode<float> kInputReal[] = {pide::make_real_mode<float>(1.0, 0.7e-3, kInputSegments[0]),
                                                pide::make_real_mode<float>(0.995, -0.2e-3, kInputSegments[0]),
                                                pide::make_real_mode<float>(0.98, 0.1e-3, kInputSegments[0])};
constexpr pide::PairMode<float> kInputPairs[] = {
    pide::make_pair_mode<float>({1.0099, 0.0050}, {1e-8, 1e-8}, kInputSegments[0]),
    pide::make_pair_mode<float>({0.9990, 0.0100}, {0.1e-3, -0.1e-3}, kInputSegments[0]),
    pide::make_pair_mode<float>({0.9900, 0.0300}, {0.05e-3, 0.02e-3}, kInputSegments[0])};
constexpr std::uint32_t kOutletDirectLags[] = {0, 1, 999, 2001, 2002};
constexpr float kOutletDirect[] = {0.4e-3f, 1.1e-3f, 0.2e-3f, -0.3e-3f, 0.1e-3f};
constexpr std::uint32_t kInputDirectLags[] = {0, 1, 999, 1000};
constexpr float kInputDirect[] = {0.3e-3f, 0.6e-3f, 0.2e-3f, 0.1e-3f};

constexpr auto kOutletBlocks = direct_blocks<direct_block_count(kOutletDirectLags)>(kOutletDirectLags, kOutletDirect);
constexpr auto kInputBlocks = direct_blocks<direct_block_count(kInputDirectLags)>(kInputDirectLags, kInputDirect);

constexpr pide::ExponentialTables<float> kOutletTables =
    exponential_tables(kOutletSegments, kOutletReal, kOutletPairs, kOutletBlocks);
constexpr pide::ExponentialTables<float> kInputTables =
    exponential_tables(kInputSegments, kInputReal, kInputPairs, kInputBlocks);

float g_outlet_state[pide::exponential_state_words(kOutletSegments, std::size(kOutletSegments))];
float g_input_state[pide::exponential_state_words(kInputSegments, std::size(kInputSegments))];
std::uint32_t g_outlet_phases[std::size(kOutletSegments) * pide::kSegmentPhaseWords];
std::uint32_t g_input_phases[std::size(kInputSegments) * pide::kSegmentPhaseWords];
float g_outlet_ring[pide::ring_storage_words(kOutletSlots)];
float g_input_ring[pide::ring_storage_words(kInputSlots)];

constexpr std::size_t kOutletCoefficientWords = pide::ring_coefficient_words(kOutletSlots);
constexpr std::size_t kInputCoefficientWords = pide::ring_coefficient_words(kInputSlots);
struct DirectTables {
    float outlet[kOutletCoefficientWords];
    float input[kInputCoefficientWords];
};
constexpr DirectTables direct_tables() {
    DirectTables t{};
    for (std::size_t i = 0; i < kOutletSlots; ++i) t.outlet[i] = static_cast<float>(i % 17) * 1e-4f;
    for (std::size_t i = 0; i < kInputSlots; ++i) t.input[i] = static_cast<float>(i % 11) * 1e-4f;
    return t;
}
constexpr DirectTables kDirect = direct_tables();  // flash, like the tables

volatile std::uint32_t& reg(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }
constexpr std::uintptr_t kSysTickControl = 0xE000E010u, kSysTickReload = 0xE000E014u, kSysTickValue = 0xE000E018u;
std::uint32_t systick_now() { return reg(kSysTickValue); }
std::uint32_t ticks_between(std::uint32_t start, std::uint32_t end) { return (start - end) & 0x00FFFFFFu; }
[[gnu::noinline]] void spin(std::uint32_t iterations) {
    __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(iterations) : : "cc");
}

struct Stats {
    std::uint32_t min = 0xFFFFFFFFu, max = 0;
    double sum = 0.0;
    std::uint32_t count = 0;
    void add(std::uint32_t t) {
        min = t < min ? t : min;
        max = t > max ? t : max;
        sum += static_cast<double>(t);
        ++count;
    }
};

[[gnu::noinline]] float exponential_step(std::size_t outlet_head, std::size_t input_head) {
    const float a = pide::exponential_step(kOutletTables, {g_outlet_state, g_outlet_phases}, g_outlet_ring,
                                           kOutletSlots, outlet_head);
    const float b =
        pide::exponential_step(kInputTables, {g_input_state, g_input_phases}, g_input_ring, kInputSlots, input_head);
    return a + b;
}
[[gnu::noinline]] float direct_step(std::size_t outlet_head, std::size_t input_head) {
    pide::DotLanes<float> lanes;
    pide::ring_accumulate(lanes, kDirect.outlet, g_outlet_ring, kOutletSlots, outlet_head);
    pide::ring_accumulate(lanes, kDirect.input, g_input_ring, kInputSlots, input_head);
    return pide::lanes_total(lanes);
}

}  // namespace

int main() {
    reg(kSysTickReload) = 0x00FFFFFFu;
    reg(kSysTickValue) = 0u;
    reg(kSysTickControl) = 5u;
    constexpr std::uint32_t kSpin = 1000000u;
    const std::uint32_t c0 = systick_now();
    spin(kSpin);
    const double instructions_per_tick = 2.0 * kSpin / static_cast<double>(ticks_between(c0, systick_now()));

    pide::exponential_reset(kOutletTables, {g_outlet_state, g_outlet_phases});
    pide::exponential_reset(kInputTables, {g_input_state, g_input_phases});
    Stats exponential, direct, empty;
    std::size_t outlet_head = 0, input_head = 0;
    float sink = 0.0f, walk = 0.0f;
    constexpr std::size_t kSteps = 3000;
    for (std::size_t k = 0; k < kSteps; ++k) {
        walk = 0.999f * walk + 0.01f * static_cast<float>(static_cast<int>((k * 2654435761u) >> 28) - 8);
        outlet_head = pide::ring_previous_slot(outlet_head, kOutletSlots);
        g_outlet_ring[outlet_head] = walk;
        pide::ring_refresh_mirror(g_outlet_ring, kOutletSlots);
        input_head = pide::ring_previous_slot(input_head, kInputSlots);
        g_input_ring[input_head] = k % 500 == 7 ? 1e30f : -walk;  // spikes do not change the path
        pide::ring_refresh_mirror(g_input_ring, kInputSlots);
        std::uint32_t start = systick_now();
        std::uint32_t end = systick_now();
        empty.add(ticks_between(start, end));
        start = systick_now();
        const float e = exponential_step(outlet_head, input_head);
        end = systick_now();
        exponential.add(ticks_between(start, end));
        start = systick_now();
        const float d = direct_step(outlet_head, input_head);
        end = systick_now();
        direct.add(ticks_between(start, end));
        sink += e + d;
    }
    const double overhead = static_cast<double>(empty.min);
    auto print = [&](const char* name, const Stats& s) {
        std::printf("%s_min = %.0f instructions\n", name, (s.min - overhead) * instructions_per_tick);
        std::printf("%s_max = %.0f instructions\n", name, (s.max - overhead) * instructions_per_tick);
        std::printf("%s_mean = %.1f instructions\n", name, (s.sum / s.count - overhead) * instructions_per_tick);
    };
    print("exponential_history_step", exponential);
    print("direct_history_step", direct);
    std::printf(
        "exponential_state_words = %u words\n",
        static_cast<unsigned>(
            (sizeof g_outlet_state + sizeof g_input_state + sizeof g_outlet_phases + sizeof g_input_phases) / 4));
    std::printf("exponential_table_bytes = %u bytes\n",
                static_cast<unsigned>(sizeof kOutletReal + sizeof kOutletPairs + sizeof kInputReal +
                                      sizeof kInputPairs + sizeof kOutletSegments + sizeof kInputSegments +
                                      sizeof kOutletBlocks + sizeof kInputBlocks));
    std::printf("direct_table_bytes = %u bytes\n", static_cast<unsigned>(sizeof kDirect));
    std::printf("sink = %g\n", static_cast<double>(sink));
    std::printf("timer_resolution = %.0f instructions\n", instructions_per_tick);
    // A step is timed to one SysTick tick: min and max may differ by that quantum only.
    if (exponential.max - exponential.min > 1u) {
        std::printf("FAIL: exponential steps take %u to %u ticks (not constant)\n",
                    static_cast<unsigned>(exponential.min), static_cast<unsigned>(exponential.max));
        return 3;
    }
    std::printf("PASS\n");
    return 0;
}
