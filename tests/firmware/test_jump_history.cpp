// copy_jump_corrected (jump_history.hpp), both its shapes (the sensors one by
// one in two runs, as on the host, and in pairs in three runs, as on Thumb-2,
// here with the portable pairs), against a modulo-indexed reference:
// for ring lengths, strides and sensor counts that put the ring's wrap before,
// among and after the sensors, at every head, out[j] = sample - h at lag
// j*stride (slot (head + j*stride) mod slots), the fallback where the sample is
// bad (NaN, inf, or the largest double less a half jump of -0.9 times it), and
// the count of bad samples. The ring sits between NaN guards and its
// mirror words are NaN, so a read of anything but its slots poisons a result.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "pide/history_ring.hpp"
#include "pide/jump_history.hpp"

namespace {

double jump_value(std::size_t slot) {
    return slot % 17 == 5 ? -0.9 * std::numeric_limits<double>::max()
                          : 0.25 * std::sin(1.7 * static_cast<double>(slot) + 0.3);
}
double sample_value(std::size_t j, std::size_t head) {
    return std::cos(0.31 * static_cast<double>(j) + 0.07 * static_cast<double>(head));
}

enum class Shape { runs, pairs };

/// Checks every head; returns the finite samples whose difference overflowed.
template <bool kCheckRange>
std::size_t check_every_head(Shape shape, std::size_t slots, std::size_t stride, std::size_t n, bool in_place) {
    std::size_t overflows = 0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::size_t guard = 16;
    std::vector<double> words(pide::ring_storage_words(slots) + 2 * guard, nan);
    double* jumps = words.data() + guard;
    for (std::size_t s = 0; s < slots; ++s) jumps[s] = jump_value(s);
    const double lo = -0.9, hi = 0.9;
    for (std::size_t head = 0; head < slots; ++head) {
        CAPTURE(head);
        std::vector<double> samples(n), fallback(n), out(n, nan);
        std::uint32_t expected_bad = 0;
        for (std::size_t j = 0; j < n; ++j) {
            samples[j] = sample_value(j, head);
            fallback[j] = 10.0 + static_cast<double>(j);
            if ((j + head) % 5 == 2) samples[j] = nan;
            if ((j + head) % 7 == 3) samples[j] = std::numeric_limits<double>::infinity();
            if ((j + head) % 11 == 4) samples[j] = std::numeric_limits<double>::max();  // less -0.9 max: inf
        }
        double* target = in_place ? fallback.data() : out.data();
        const std::vector<double> fallback_before = fallback;
        const std::uint32_t bad =
            shape == Shape::runs ? pide::detail::copy_jump_corrected_in_runs<kCheckRange>(
                                       samples.data(), fallback.data(), target, n, jumps, head, slots, stride, lo, hi)
                                 : pide::detail::copy_jump_corrected_in_pairs<kCheckRange>(
                                       samples.data(), fallback.data(), target, n, jumps, head, slots, stride, lo, hi);
        for (std::size_t j = 0; j < n; ++j) {
            CAPTURE(j);
            const double x = samples[j];
            const double z = x - jump_value((head + j * stride) % slots);
            const bool good = std::isfinite(z) && (!kCheckRange || (x >= lo && x <= hi));
            expected_bad += good ? 0u : 1u;
            overflows += std::isfinite(x) && !std::isfinite(z) ? 1u : 0u;
            const double expected = good ? z : fallback_before[j];
            CHECK(target[j] == expected);
        }
        CHECK(bad == expected_bad);
    }
    return overflows;
}

}  // namespace

TEST_CASE("copy_jump_corrected: every head, the wrap before, among and after the sensors") {
    struct Ring {
        std::size_t slots, stride, n;
    };
    std::size_t overflows = 0;
    // (n - 1) * stride < slots; n = 1 and n = 2, the last sensor at the last slot, strides 1..10.
    for (const Ring s : {Ring{1, 1, 1}, Ring{2, 1, 2}, Ring{5, 1, 1}, Ring{5, 1, 5}, Ring{7, 2, 4}, Ring{9, 3, 3},
                         Ring{10, 3, 4}, Ring{31, 1, 10}, Ring{31, 10, 4}, Ring{31, 3, 11}, Ring{301, 1, 100},
                         Ring{301, 3, 100}, Ring{301, 3, 101}, Ring{91, 10, 10}}) {
        CAPTURE(s.slots);
        CAPTURE(s.stride);
        CAPTURE(s.n);
        for (const Shape shape : {Shape::runs, Shape::pairs}) {
            CAPTURE(shape == Shape::pairs);
            overflows += check_every_head<false>(shape, s.slots, s.stride, s.n, false);
            overflows += check_every_head<false>(shape, s.slots, s.stride, s.n, true);
            overflows += check_every_head<true>(shape, s.slots, s.stride, s.n, false);
        }
    }
    CHECK(overflows > 0);  // the case of a finite sample whose difference overflows was met
}
