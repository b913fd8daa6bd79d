// pide/dot_product.hpp - the one inner loop of the controller (C++17, no libm).
//
//     dot(a, b, n) = sum_{i<n} a_i b_i
//
// Four independent accumulators (summed pairwise at the end) break the
// floating-point add dependency chain; the tail of n mod 4 is handled after
// the unrolled body.
#pragma once

#include <cstddef>

namespace pide {

template <class Scalar>
inline Scalar dot(const Scalar* a, const Scalar* b, std::size_t n) noexcept {
    Scalar s0 = Scalar(0), s1 = Scalar(0), s2 = Scalar(0), s3 = Scalar(0);
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        s0 += a[i] * b[i];
        s1 += a[i + 1] * b[i + 1];
        s2 += a[i + 2] * b[i + 2];
        s3 += a[i + 3] * b[i + 3];
    }
    for (; i < n; ++i) s0 += a[i] * b[i];
    return (s0 + s1) + (s2 + s3);
}

}  // namespace pide
