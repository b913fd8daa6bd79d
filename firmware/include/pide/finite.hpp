// pide/finite.hpp - branch-free handling of non-finite samples (no libm).
//
// A value is finite unless all its exponent bits are set (inf or NaN). The
// test and the replacement work on the IEEE-754 bit pattern with integer
// masks, so a bad sample costs the same instructions as a good one:
//
//     bad  = (bits(x) & exponent_mask) == exponent_mask          (0 or 1)
//     mask = 0 - bad                                              (all ones if bad)
//     out  = bits(x) & ~mask | bits(fallback) & mask
#pragma once

#include <cstdint>
#include <cstring>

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
}  // namespace detail

/// 1 when x is inf or NaN, else 0.
template <class Scalar>
inline std::uint32_t not_finite(Scalar x) noexcept {
    using Bits = detail::FloatBits<Scalar>;
    return static_cast<std::uint32_t>((detail::bits_of(x) & Bits::exponent_mask) == Bits::exponent_mask);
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
    return detail::from_bits<Scalar>(static_cast<Bits>((detail::bits_of(x) & ~mask) | (detail::bits_of(fallback) & mask)));
}

/// x if finite, else fallback; adds 1 to bad_count for a non-finite x.
template <class Scalar>
inline Scalar finite_or(Scalar x, Scalar fallback, std::uint32_t& bad_count) noexcept {
    const std::uint32_t bad = not_finite(x);
    bad_count += bad;
    return select_fallback(bad, x, fallback);
}

}  // namespace pide
