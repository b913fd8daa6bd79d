// Row-major packed storage of the upper triangle j >= i of an (N+1) x (N+1) table:
//
//     value(i, j) at [row_offset(i) + (j - i)],  row_offset(i) = i (N+1) - i (i-1)/2
//
//     row 0: j = 0..N | row 1: j = 1..N | ... | row N: j = N      ((N+1)(N+2)/2 values)
#pragma once

#include <cstddef>

namespace pide::solver::detail {

constexpr std::size_t packed_row_offset(std::size_t i, std::size_t grid) {
    return i * (grid + 1) - (i * (i == 0 ? 0 : i - 1)) / 2;
}

constexpr std::size_t packed_size(std::size_t grid) { return (grid + 1) * (grid + 2) / 2; }

}  // namespace pide::solver::detail
