// The plant sampled on the solver grid, and the trapezoid Volterra integral
// of a row swept upward in y.
//
//     c_nodes[i]                = c(x_i)
//     f_by_y[j*(N+1) + i]       = f(x_i, y_j)      (row j: the integrand of node j, contiguous in i)
//
//     RowIntegral over v_lo..v_j (trapezoid, h = 1/N), row[m - lo] = v_m:
//       \int_{y_lo}^{y_j} v(th) f(th, y_j) dth = explicit_part(j) + diagonal(j) v_j
//       explicit_part(j) = h [v_lo f(lo,j)/2 + sum_{lo<m<j} v_m f(m,j)]   (0 for j = lo)
//       diagonal(j)      = h f(j,j)/2                                     (0 for j = lo)
//     Dense: a contiguous dot product per node. Separable f = sum_r a_r b_r:
//       explicit_part(j) = sum_r b_r(j) Q_r,  Q_r the running sum of h w_m v_m a_r(m),
//       updated by commit(j, v_j) in O(rank). The factors come from cross_approximation()
//       (low_rank.hpp), which samples f on a few rows, columns and a check lattice only.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <optional>
#include <vector>

#include "pide/solver/low_rank.hpp"
#include "pide/solver/plant.hpp"
#include "pide/solver/solve.hpp"

namespace pide::solver::detail {

struct SampledPlant {
    std::size_t grid = 0;  ///< N
    double step = 0.0;     ///< h = 1/N
    std::vector<double> c_nodes;
    std::vector<double> f_by_y;  ///< empty on the separable path
    std::optional<LowRank> low_rank;
    std::vector<double> f_diagonal;  ///< f(x_j, y_j) (or its separable value), j = 0..N
    /// 1 / (1 - (h/2) diagonal(j)) = 1 / (1 - h^2 f(j,j)/4): the implicit same-row factor of a
    /// trapezoid step of length h along a characteristic (both marches), j = 0..N.
    std::vector<double> implicit_inverse;

    std::size_t rank() const { return low_rank ? low_rank->rank : 0; }
    double approximation_error() const { return low_rank ? low_rank->relative_error : 0.0; }
};

SampledPlant sample_plant(const Plant& plant, std::size_t grid, const SolveOptions& options);

/// Contiguous dot product sum_{m < count} a[m] b[m], in a fixed order (AVX2 when
/// the machine has it, the same sums and roundings as dot_portable()).
double dot(const double* a, const double* b, std::size_t count);
double dot_portable(const double* a, const double* b, std::size_t count);

/// The Volterra row integral; Rank and Dense are compile-time so the running
/// sums of the separable path live in registers.
template <std::size_t Rank, bool Dense>
class RowIntegral {
public:
    /// `row` holds v_m at row[m - lo]; it is read on the dense path only.
    RowIntegral(const SampledPlant& plant, const double* row, std::size_t lo) : plant_(plant), row_(row), lo_(lo) {
        if constexpr (!Dense) {
            for (std::size_t r = 0; r < Rank; ++r) {
                a_[r] = plant.low_rank->a[r].data();
                b_[r] = plant.low_rank->b[r].data();
            }
        }
    }

    /// f(x_i, y_j) as the integral sees it (the samples, or the separable sum).
    double f_at(std::size_t i, std::size_t j) const {
        if constexpr (Dense) {
            return plant_.f_by_y[j * (plant_.grid + 1) + i];
        } else {
            double value = 0.0;
            for (std::size_t r = 0; r < Rank; ++r) value += a_[r][i] * b_[r][j];
            return value;
        }
    }

    double explicit_part(std::size_t j) const {
        if (j == lo_) return 0.0;
        if constexpr (Dense) {
            const double* f_row = plant_.f_by_y.data() + j * (plant_.grid + 1) + lo_;
            return plant_.step * (0.5 * row_[0] * f_row[0] + dot(row_ + 1, f_row + 1, j - lo_ - 1));
        } else {
            double sum = 0.0;
            for (std::size_t r = 0; r < Rank; ++r) sum += b_[r][j] * running_[r];
            return sum;
        }
    }
    double diagonal(std::size_t j) const { return j == lo_ ? 0.0 : 0.5 * plant_.step * plant_.f_diagonal[j]; }
    /// Records v_j (call for j = lo, lo+1, ... in order).
    void commit(std::size_t j, double value) {
        if constexpr (!Dense) {
            const double weight = (j == lo_ ? 0.5 : 1.0) * plant_.step * value;
            for (std::size_t r = 0; r < Rank; ++r) running_[r] += weight * a_[r][j];
        }
    }

private:
    const SampledPlant& plant_;
    const double* row_;
    std::size_t lo_;
    std::array<const double*, Rank> a_{};
    std::array<const double*, Rank> b_{};
    std::array<double, Rank> running_{};
};

/// The rank the separable path is compiled for: the rank up to 8, else the
/// next of 12, 16, 24, 32 (the factors are padded with zeros up to it).
constexpr std::size_t padded_rank(std::size_t rank) {
    if (rank <= 8) return rank;
    if (rank <= 12) return 12;
    if (rank <= 16) return 16;
    return rank <= 24 ? 24 : 32;
}

/// Calls body.template operator()<Rank, Dense>() for the plant's path.
template <class Body>
decltype(auto) with_row_integral(const SampledPlant& plant, Body&& body) {
    if (!plant.low_rank) return body.template operator()<0, true>();
    switch (padded_rank(plant.low_rank->rank)) {
    case 0: return body.template operator()<0, false>();
    case 1: return body.template operator()<1, false>();
    case 2: return body.template operator()<2, false>();
    case 3: return body.template operator()<3, false>();
    case 4: return body.template operator()<4, false>();
    case 5: return body.template operator()<5, false>();
    case 6: return body.template operator()<6, false>();
    case 7: return body.template operator()<7, false>();
    case 8: return body.template operator()<8, false>();
    case 12: return body.template operator()<12, false>();
    case 16: return body.template operator()<16, false>();
    case 24: return body.template operator()<24, false>();
    default: return body.template operator()<32, false>();
    }
}

}  // namespace pide::solver::detail
