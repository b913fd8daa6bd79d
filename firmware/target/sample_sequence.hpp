// Deterministic test signal for the target example, computed with integer
// arithmetic only so that the host (which computes the expected outputs) and
// the target see bit-identical samples.
//
//     u(y_j, t_k) = w(k - j S) / 4096,   S = steps per sensor gap (dy/T, rounded)
//
// a wave travelling at speed 1 like the plant's transport; w is a sum of two
// triangle waves and a small hash term (integers of magnitude < 2^13, exact in
// float). Some samples are replaced by NaN to exercise the bad-sample path:
// sensor 7 at steps k % 997 == 5, the outlet at steps 1500..1502 (a run
// shorter than the default fault threshold) and 3000..3009 (a longer one).
// An outlet-feedback example reads the outlet alone: y(t_k) = w(k) / 4096,
// with the same NaN runs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace pide_example {

inline constexpr std::size_t kSteps = 4500;

constexpr std::int32_t triangle(std::int64_t i, std::int32_t period, std::int32_t amplitude) {
    std::int64_t phase = i % period;
    if (phase < 0) phase += period;
    const std::int64_t half = period / 2;
    const std::int64_t rising = phase < half ? phase : period - phase;  // 0..half
    return static_cast<std::int32_t>((2 * rising - half) * amplitude / half);
}

constexpr std::int32_t hash_term(std::int64_t i) {
    std::uint32_t h = static_cast<std::uint32_t>(i) * 2654435761u;
    h ^= h >> 15;
    h *= 0x2c1b3c6du;
    h ^= h >> 12;
    return static_cast<std::int32_t>(h % 257u) - 128;
}

constexpr std::int32_t wave(std::int64_t i) {
    return triangle(i, 1730, 3000) + triangle(i + 311, 397, 700) + hash_term(i);
}

/// Sample of sensor j (0..sensor_count-1, the last is the outlet) at step k.
template <class Scalar>
Scalar sample(std::size_t j, std::size_t k, std::size_t sensor_count, std::size_t steps_per_gap) {
    const bool outlet = j + 1 == sensor_count;
    const bool bad = (j == 7 && k % 997 == 5) || (outlet && ((k >= 1500 && k < 1503) || (k >= 3000 && k < 3010)));
    if (bad) return std::numeric_limits<Scalar>::quiet_NaN();
    const std::int64_t index = static_cast<std::int64_t>(k) - static_cast<std::int64_t>(j * steps_per_gap);
    return static_cast<Scalar>(wave(index)) / Scalar(4096);
}

/// The outlet sample y(t_k) of an outlet-feedback example (one sensor, the outlet).
template <class Scalar>
Scalar outlet_sample(std::size_t k) {
    return sample<Scalar>(0, k, 1, 0);
}

}  // namespace pide_example
