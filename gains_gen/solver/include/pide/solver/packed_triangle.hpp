// pide/solver/packed_triangle.hpp - the upper triangle i <= j of an (N+1) x (N+1) table,
// stored without the lower half ((N+1)(N+2)/2 values), in one of two orders:
//
//     by rows     value(i, j) at [row_offset(i) + (j - i)],   row_offset(i) = i (N+1) - i (i-1)/2
//                 row 0: j = 0..N | row 1: j = 1..N | ... | row N: j = N
//                 (K and the plant's f: their integrals read a row from the diagonal on)
//     by columns  value(i, j) at [column_offset(j) + i],      column_offset(j) = j (j+1)/2
//                 column 0: i = 0 | column 1: i = 0..1 | ... | column N: i = 0..N
//                 (the observer gain P: its integral reads a column up to the diagonal)
#pragma once

#include <cstddef>

namespace pide::solver {

struct PackedTriangle {
    std::size_t grid = 0;  ///< N

    constexpr std::size_t size() const { return (grid + 1) * (grid + 2) / 2; }
    constexpr std::size_t row_offset(std::size_t i) const { return i * (grid + 1) - (i * (i == 0 ? 0 : i - 1)) / 2; }
    constexpr std::size_t column_offset(std::size_t j) const { return j * (j + 1) / 2; }
};

}  // namespace pide::solver
