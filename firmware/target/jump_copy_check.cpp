// The sensor row's jump-corrected copy (pide/jump_history.hpp; on the target
// its pairs run in Thumb-2 assembly) against a modulo-indexed reference, on
// the target: for ring lengths, strides and sensor counts that put the ring's
// wrap before, among and after the sensors (odd and even counts), at every
// head, out[j] = sample - h at slot (head + j stride) mod slots, the fallback
// where the sample is NaN, infinite or its difference overflows (the largest
// float less a half jump of -3e38), and the count of bad samples; in place
// (out = fallback) and not. The ring sits between NaN guards and its mirror
// words are NaN, so a read of anything but its slots poisons a result; the two
// words past the sensors' outputs must keep their NaN. Prints PASS, or FAIL
// and the first difference (exit 3).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include "pide/history_ring.hpp"
#include "pide/jump_history.hpp"

namespace {

constexpr std::size_t kMaxSlots = 301;
constexpr std::size_t kMaxSensors = 101;
constexpr std::size_t kGuard = 16;
constexpr std::size_t kPastEnd = 2;  // output words past the sensors, never written

float g_ring_words[pide::ring_storage_words(kMaxSlots) + 2 * kGuard];
float g_samples[kMaxSensors], g_fallback[kMaxSensors + kPastEnd], g_out[kMaxSensors + kPastEnd];
std::size_t g_overflows = 0;  // finite samples whose difference overflowed

struct Shape {
    std::size_t slots, stride, n;
};

float jump_value(std::size_t slot) {
    return slot % 17 == 5 ? -3e38f : 0.25f * static_cast<float>((slot * 37u) % 101u) / 101.0f - 0.1f;
}

std::uint32_t bits(float x) {
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

/// The sample of sensor j at this head: a smooth value, NaN, inf, or one whose difference overflows.
float sample_value(std::size_t j, std::size_t head) {
    const std::size_t k = j + head;
    if (k % 5 == 2) return std::numeric_limits<float>::quiet_NaN();
    if (k % 7 == 3) return -std::numeric_limits<float>::infinity();
    if (k % 11 == 4) return std::numeric_limits<float>::max();  // minus a half jump of -3e38: inf
    return static_cast<float>(static_cast<int>(k % 13u) - 6) * 0.125f + 0.01f * static_cast<float>(j);
}

bool check_every_head(const Shape& s, bool in_place) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float& w : g_ring_words) w = nan;
    float* jumps = g_ring_words + kGuard;
    for (std::size_t slot = 0; slot < s.slots; ++slot) jumps[slot] = jump_value(slot);
    for (std::size_t head = 0; head < s.slots; ++head) {
        for (std::size_t j = 0; j < s.n; ++j) {
            g_samples[j] = sample_value(j, head);
            g_fallback[j] = 10.0f + static_cast<float>(j);
        }
        for (std::size_t j = 0; j < s.n + kPastEnd; ++j) g_out[j] = nan;
        for (std::size_t j = s.n; j < s.n + kPastEnd; ++j) g_fallback[j] = nan;
        float* target = in_place ? g_fallback : g_out;
        const std::uint32_t bad = pide::copy_jump_corrected<false>(g_samples, g_fallback, target, s.n, jumps, head,
                                                                   s.slots, s.stride, 0.0f, 0.0f);
        std::uint32_t expected_bad = 0;
        for (std::size_t j = 0; j < s.n; ++j) {
            const float z = g_samples[j] - jump_value((head + j * s.stride) % s.slots);
            const bool good = (bits(z) & 0x7f800000u) != 0x7f800000u;
            expected_bad += good ? 0u : 1u;
            if (!good && (bits(g_samples[j]) & 0x7f800000u) != 0x7f800000u) ++g_overflows;
            const float expected = good ? z : 10.0f + static_cast<float>(j);
            if (bits(target[j]) != bits(expected)) {
                std::printf("FAIL: slots %u stride %u n %u head %u sensor %u: %.9g, expected %.9g\n",
                            static_cast<unsigned>(s.slots), static_cast<unsigned>(s.stride), static_cast<unsigned>(s.n),
                            static_cast<unsigned>(head), static_cast<unsigned>(j), static_cast<double>(target[j]),
                            static_cast<double>(expected));
                return false;
            }
        }
        for (std::size_t j = s.n; j < s.n + kPastEnd; ++j)
            if (bits(target[j]) != bits(nan)) {
                std::printf("FAIL: slots %u stride %u n %u head %u: output word %u past the sensors written\n",
                            static_cast<unsigned>(s.slots), static_cast<unsigned>(s.stride), static_cast<unsigned>(s.n),
                            static_cast<unsigned>(head), static_cast<unsigned>(j));
                return false;
            }
        if (bad != expected_bad) {
            std::printf("FAIL: slots %u stride %u n %u head %u: %u bad samples, expected %u\n",
                        static_cast<unsigned>(s.slots), static_cast<unsigned>(s.stride), static_cast<unsigned>(s.n),
                        static_cast<unsigned>(head), static_cast<unsigned>(bad), static_cast<unsigned>(expected_bad));
            return false;
        }
    }
    return true;
}

}  // namespace

int main() {
    // (n - 1) stride < slots; n = 1, 2 and odd counts, the last sensor at the last slot, strides 1..10.
    constexpr Shape kShapes[] = {{1, 1, 1},    {2, 1, 2},     {5, 1, 1},     {5, 1, 5},     {7, 2, 4},
                                 {9, 3, 3},    {10, 3, 4},    {31, 1, 10},   {31, 10, 4},   {31, 3, 11},
                                 {91, 10, 10}, {301, 3, 100}, {301, 3, 101}, {301, 1, 100}, {100, 1, 100}};
    std::size_t heads = 0;
    for (const Shape& s : kShapes) {
        if (!check_every_head(s, false) || !check_every_head(s, true)) return 3;
        heads += 2 * s.slots;
    }
    if (g_overflows == 0) {
        std::printf("FAIL: no finite sample's difference overflowed\n");
        return 3;
    }
    std::printf("jump_copy_check_heads = %u\n", static_cast<unsigned>(heads));
    std::printf("jump_copy_check_overflows = %u\n", static_cast<unsigned>(g_overflows));
    std::printf("PASS\n");
    return 0;
}
