// pide/finite.hpp - branch-free handling of non-finite samples (no libm).
//
// A value is finite unless all its exponent bits are set (inf or NaN). The
// test and the replacement work on the IEEE-754 bit pattern with integer
// arithmetic, so a bad sample costs the same instructions as a good one:
//
//     bad  = ((bits(x) & E) + lowest bit of E) >> (width - 1)    (0 or 1, E = exponent mask)
//     mask = 0 - bad                                              (all ones if bad)
//     out  = bits(x) & ~mask | bits(fallback) & mask
//
// A sample range [lo, hi] (sensor_range) uses the same ordering: NaN and
// values outside it are bad.
//
// Ordered comparisons use the same bits: key(x) = 2^(w-1) + (x < 0 ? -|x| : |x|)
// (w = bit width, |x| = bits without the sign) orders finite values and
// infinities as the reals do (-0 = +0), and a < b on keys is the borrow of
// key(a) - key(b), computed with integer logic only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

/// Before a loop whose iterations are independent (the compiler may vectorise it without
/// checking for overlap): GCC's ivdep, clang's assume_safety.
#if defined(__clang__)
#define PIDE_LOOP_INDEPENDENT _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define PIDE_LOOP_INDEPENDENT _Pragma("GCC ivdep")
#else
#define PIDE_LOOP_INDEPENDENT
#endif

/// 1 on Thumb-2 with a single-precision FPU (Cortex-M4F, M7): the selects and ring wraps of the
/// step are conditional instructions in IT blocks there (the same instructions whether taken or
/// not). PIDE_PORTABLE_SELECT keeps the portable integer masks, which give the same values.
#if defined(__arm__) && defined(__thumb2__) && defined(__ARM_FP) && (__ARM_FP & 4) && !defined(PIDE_PORTABLE_SELECT)
#define PIDE_THUMB2_SELECTS 1
#else
#define PIDE_THUMB2_SELECTS 0
#endif

namespace pide {

namespace detail {
template <class Scalar>
struct FloatBits;
template <>
struct FloatBits<float> {
    using type = std::uint32_t;
    static constexpr type exponent_mask = 0x7F800000u;
};
template <>
struct FloatBits<double> {
    using type = std::uint64_t;
    static constexpr type exponent_mask = 0x7FF0000000000000ull;
};

template <class Scalar>
inline typename FloatBits<Scalar>::type bits_of(Scalar x) noexcept {
    typename FloatBits<Scalar>::type b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}
template <class Scalar>
inline Scalar from_bits(typename FloatBits<Scalar>::type b) noexcept {
    Scalar x;
    std::memcpy(&x, &b, sizeof x);
    return x;
}
/// (x & exponent) + the lowest exponent bit reaches the sign bit only when every exponent bit is set.
template <class Bits>
constexpr Bits bad_bit(Bits x, Bits exponent) noexcept {
    return static_cast<Bits>(((x & exponent) + (exponent & ~(exponent << 1))) >> (8 * sizeof(Bits) - 1));
}
template <class Bits>
constexpr Bits top_bit(Bits x) noexcept {
    return static_cast<Bits>(x >> (8 * sizeof(Bits) - 1));
}
/// key(x) above: monotone in the real value of x (not for NaN).
template <class Bits>
constexpr Bits order_key(Bits x) noexcept {
    constexpr Bits sign = static_cast<Bits>(Bits{1} << (8 * sizeof(Bits) - 1));
    const Bits magnitude = static_cast<Bits>(x & ~sign);
    const Bits negative = static_cast<Bits>(Bits{0} - top_bit(x));
    return static_cast<Bits>(sign + static_cast<Bits>((magnitude ^ negative) - negative));
}
/// 1 when a < b (unsigned), else 0: the borrow of a - b.
template <class Bits>
constexpr Bits less_bit(Bits a, Bits b) noexcept {
    return top_bit(static_cast<Bits>((~a & b) | ((~a | b) & static_cast<Bits>(a - b))));
}
/// x + 1 stopping at the largest value, times take (0 or 1).
template <class Bits>
constexpr Bits saturating_increment_or_zero(Bits x, Bits take) noexcept {
    const Bits next = static_cast<Bits>(x + 1u);
    const Bits carry = top_bit(static_cast<Bits>(x & ~next));
    return static_cast<Bits>(static_cast<Bits>(next - carry) * take);
}
}  // namespace detail

/// x, hidden from the optimizer (an empty asm on GCC and Clang), so that code that depends
/// on it keeps the shape it is written in: a loop of opaque(2) trips stays one loop instead
/// of two copies whose instruction counts may differ.
template <class Integer>
inline Integer opaque(Integer x) noexcept {
#if defined(__GNUC__)
    __asm__("" : "+r"(x));
#endif
    return x;
}

/// 1 when x is inf or NaN, else 0.
template <class Scalar>
inline std::uint32_t not_finite(Scalar x) noexcept {
    using Bits = detail::FloatBits<Scalar>;
    return static_cast<std::uint32_t>(detail::bad_bit(detail::bits_of(x), Bits::exponent_mask));
}

template <class Scalar>
inline bool is_finite(Scalar x) noexcept {
    return not_finite(x) == 0u;
}

/// take_fallback ? fallback : x, without a branch (take_fallback is 0 or 1).
template <class Scalar>
inline Scalar select_fallback(std::uint32_t take_fallback, Scalar x, Scalar fallback) noexcept {
    using Bits = typename detail::FloatBits<Scalar>::type;
    const Bits mask = static_cast<Bits>(Bits{0} - static_cast<Bits>(take_fallback));
    const Bits keep = detail::bits_of(x);
    return detail::from_bits<Scalar>(static_cast<Bits>(keep ^ ((keep ^ detail::bits_of(fallback)) & mask)));
}
#if PIDE_THUMB2_SELECTS
/// Thumb-2 with a single-precision FPU: a conditional register move in an IT block (executed
/// or not, the same instructions), 3 instructions instead of the round trip through the core registers.
template <>
inline float select_fallback<float>(std::uint32_t take_fallback, float x, float fallback) noexcept {
    __asm__("cmp %[take], #0\n\tit ne\n\tvmovne.f32 %[x], %[fallback]"
            : [x] "+t"(x)
            : [take] "r"(take_fallback), [fallback] "t"(fallback)
            : "cc");
    return x;
}
#endif

/// 1 when x is NaN, else 0.
template <class Scalar>
inline std::uint32_t is_nan_bit(Scalar x) noexcept {
    using Bits = typename detail::FloatBits<Scalar>::type;
    constexpr Bits exponent = detail::FloatBits<Scalar>::exponent_mask;
    constexpr Bits sign = static_cast<Bits>(Bits{1} << (8 * sizeof(Bits) - 1));
    const Bits mantissa = static_cast<Bits>(detail::bits_of(x) & ~exponent & ~sign);
    const Bits nonzero = detail::top_bit(static_cast<Bits>(mantissa | (Bits{0} - mantissa)));
    return not_finite(x) & static_cast<std::uint32_t>(nonzero);
}

/// clamp(x, lo, hi) when enabled (0 or 1) and x is not NaN, else x; clipped = 1
/// when the value changed. lo <= hi, both not NaN. No branch on the data.
template <class Scalar>
inline Scalar clamp_select(Scalar x, Scalar lo, Scalar hi, std::uint32_t enabled, std::uint32_t& clipped) noexcept {
    const auto kx = detail::order_key(detail::bits_of(x));
    const std::uint32_t active = enabled & (is_nan_bit(x) ^ 1u);
    const std::uint32_t below =
        active & static_cast<std::uint32_t>(detail::less_bit(kx, detail::order_key(detail::bits_of(lo))));
    const std::uint32_t above =
        active & static_cast<std::uint32_t>(detail::less_bit(detail::order_key(detail::bits_of(hi)), kx));
    clipped = below | above;
    return select_fallback(above, select_fallback(below, x, lo), hi);
}

/// x if finite, else fallback; adds 1 to bad_count for a non-finite x.
template <class Scalar>
inline Scalar finite_or(Scalar x, Scalar fallback, std::uint32_t& bad_count) noexcept {
    const std::uint32_t bad = not_finite(x);
    bad_count += bad;
    return select_fallback(bad, x, fallback);
}

/// out[i] = samples[i] if finite, else fallback[i]; returns the count of non-finite
/// samples. out may be fallback (in-place replacement) but must not overlap samples.
template <class Scalar>
inline std::uint32_t copy_finite(const Scalar* __restrict samples, const Scalar* fallback, Scalar* out,
                                 std::size_t n) noexcept {
    using Bits = typename detail::FloatBits<Scalar>::type;
    constexpr Bits exponent = detail::FloatBits<Scalar>::exponent_mask;
    Bits bad_count = 0;
    // Element i reads samples[i] and fallback[i] before writing out[i], so the
    // iterations are independent even when out == fallback.
    PIDE_LOOP_INDEPENDENT
    for (std::size_t i = 0; i < n; ++i) {
        const Bits x = detail::bits_of(samples[i]);
        const Bits bad = detail::bad_bit(x, exponent);
        const Bits mask = static_cast<Bits>(Bits{0} - bad);
        out[i] = detail::from_bits<Scalar>(static_cast<Bits>((x & ~mask) | (detail::bits_of(fallback[i]) & mask)));
        bad_count = static_cast<Bits>(bad_count + bad);
    }
    return static_cast<std::uint32_t>(bad_count);
}

/// The range a sample must lie in to be stored (sensor_range of the header);
/// disabled, only non-finite samples are bad.
template <class Scalar>
struct SampleRange {
    bool enabled = false;
    Scalar lo = Scalar(0);
    Scalar hi = Scalar(0);
};

/// 1 when x is NaN or outside [lo, hi] (lo <= hi, both finite), else 0. No branch on the data.
template <class Scalar>
inline std::uint32_t out_of_range(Scalar x, Scalar lo, Scalar hi) noexcept {
    const auto kx = detail::order_key(detail::bits_of(x));
    const auto below = detail::less_bit(kx, detail::order_key(detail::bits_of(lo)));
    const auto above = detail::less_bit(detail::order_key(detail::bits_of(hi)), kx);
    return is_nan_bit(x) | static_cast<std::uint32_t>(below | above);
}

/// x if in [lo, hi], else fallback; adds 1 to bad_count for a sample out of range or NaN.
template <class Scalar>
inline Scalar in_range_or(Scalar x, Scalar lo, Scalar hi, Scalar fallback, std::uint32_t& bad_count) noexcept {
    const std::uint32_t bad = out_of_range(x, lo, hi);
    bad_count += bad;
    return select_fallback(bad, x, fallback);
}

/// copy_finite with [lo, hi] as the good range (NaN, inf and values outside it are bad).
template <class Scalar>
inline std::uint32_t copy_in_range(const Scalar* __restrict samples, const Scalar* fallback, Scalar* out, std::size_t n,
                                   Scalar lo, Scalar hi) noexcept {
    std::uint32_t bad_count = 0;
    PIDE_LOOP_INDEPENDENT
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t bad = out_of_range(samples[i], lo, hi);
        out[i] = select_fallback(bad, samples[i], fallback[i]);
        bad_count += bad;
    }
    return bad_count;
}

}  // namespace pide
