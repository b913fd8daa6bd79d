// pide/history_ring.hpp - sampled histories stored as rings that grow downwards,
// read as two contiguous segments (no modulo per tap, no copy per step).
//
// A ring of n slots with head h holds lag l (0 = newest) at slot (h + l) mod n:
//
//     slot:   0 .. h-1          h  h+1 ...  n-1
//     lag:    n-h .. n-1        0  1   ...  n-1-h
//             `-- segment 2 --' `--- segment 1 ---'
//
// so sum_l c_l x(lag l) = dot(c, x + h, n - h) + dot(c + n - h, x, h), with
// the coefficients c in lag order. A push moves the head down by one slot.
// A ring of rows (width w) is the same ring on n*w scalars with head h*w.
#pragma once

#include <cstddef>

#include "pide/dot_product.hpp"

namespace pide {

constexpr std::size_t ring_previous_slot(std::size_t head, std::size_t slots) noexcept {
    return head == 0 ? slots - 1 : head - 1;
}

/// acc += sum_{l<n} c[l] * (lag l of the ring of n scalars whose head is `head`).
template <class Scalar>
inline void ring_accumulate(DotLanes<Scalar>& acc, const Scalar* c, const Scalar* ring, std::size_t n,
                            std::size_t head) noexcept {
    accumulate_dot(acc, c, ring + head, n - head);
    accumulate_dot(acc, c + (n - head), ring, head);
}

}  // namespace pide
