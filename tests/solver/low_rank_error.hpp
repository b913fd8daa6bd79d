// low_rank_error.hpp - how far a factorisation f ~ sum_r a_r(x) b_r(y) is from f,
// evaluated on every node (x_i, y_j) = (i, j)/grid of the full square, f called
// directly (independent of the samples the factorisation was built from).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>

#include "pide/solver/low_rank.hpp"

namespace solver_test {

struct LowRankError {
    double max_error = 0.0;  ///< max |f - sum_r a_r b_r| over the nodes
    double max_f = 0.0;      ///< max |f| over the nodes
    double relative() const { return max_f > 0.0 ? max_error / max_f : max_error; }
};

inline LowRankError low_rank_error(const std::function<double(double, double)>& f, const pide::solver::LowRank& factors,
                                   std::size_t grid) {
    LowRankError result;
    for (std::size_t i = 0; i <= grid; ++i)
        for (std::size_t j = 0; j <= grid; ++j) {
            const double x = static_cast<double>(i) / static_cast<double>(grid);
            const double y = static_cast<double>(j) / static_cast<double>(grid);
            double approximation = 0.0;
            for (std::size_t r = 0; r < factors.rank; ++r) approximation += factors.a[r][i] * factors.b[r][j];
            result.max_error = std::max(result.max_error, std::abs(f(x, y) - approximation));
            result.max_f = std::max(result.max_f, std::abs(f(x, y)));
        }
    return result;
}

}  // namespace solver_test
