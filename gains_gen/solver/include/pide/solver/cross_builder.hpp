// pide/solver/cross_builder.hpp - the residual of a cross approximation, sampled on demand.
//
//     residual(i, j) = f(x_i, y_j) - sum_{r < rank} a[r][i] b[r][j],   x_i = y_i = i/N, i, j = 0..N
//
// f is evaluated only at the nodes asked for (a residual row, a column or single
// entries), never on the whole square; each value is f minus the crosses in the
// order they were added. A cross through the pivot residual(i, j) = p adds
// a = residual(., j) (a function of x) and b = residual(i, .)/p (of y), so the new
// residual vanishes on row j and column i. The pivot strategy is the caller's:
// cross_approximation() (low_rank.hpp) uses rook pivots and a check lattice,
// host_sim's plant kernel partial pivots and a check of the whole triangle y >= x.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "pide/solver/low_rank.hpp"

namespace pide::solver {

class CrossBuilder {
public:
    /// f must outlive the builder.
    CrossBuilder(const std::function<double(double, double)>& f, std::size_t grid);

    std::size_t nodes() const { return nodes_; }
    double node(std::size_t k) const { return static_cast<double>(k) * step_; }
    /// Largest |f| over every sample taken so far.
    double largest() const { return largest_; }
    const LowRank& factors() const { return factors_; }
    LowRank take() { return std::move(factors_); }

    struct Entry {
        double sample = 0.0;    ///< f(x_i, y_j)
        double residual = 0.0;  ///< f(x_i, y_j) - sum_r a_r(i) b_r(j)
    };
    /// nullopt when f is not finite there.
    std::optional<Entry> residual_at(std::size_t i, std::size_t j);
    /// The residual row y = y_j as a function of x_i; false when f is not finite on it.
    bool residual_row(std::size_t j, std::vector<double>& row);
    /// The residual column x = x_i as a function of y_j; false when f is not finite on it.
    bool residual_column(std::size_t i, std::vector<double>& column);
    /// Adds a_r = row, b_r = column / pivot (pivot = row[i] = column[j] of the cross through (i, j)).
    void add_cross(std::vector<double> row, std::vector<double> column, double pivot);

private:
    bool sample(std::size_t i, std::size_t j, double& value);

    const std::function<double(double, double)>& f_;
    std::size_t nodes_;
    double step_;
    double largest_ = 0.0;
    LowRank factors_;
};

/// Index of the largest |values[k]| (the first of equals, NaN never) over k with
/// !excluded[k]; values.size() when every k is excluded.
std::size_t index_of_largest(const std::vector<double>& values, const std::vector<char>& excluded);

}  // namespace pide::solver
