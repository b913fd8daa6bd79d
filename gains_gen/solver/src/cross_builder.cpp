#include "pide/solver/cross_builder.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pide::solver {

CrossBuilder::CrossBuilder(const std::function<double(double, double)>& f, std::size_t grid)
    : f_(f), nodes_(grid + 1), step_(1.0 / static_cast<double>(grid)) {}

std::optional<CrossBuilder::Entry> CrossBuilder::residual_at(std::size_t i, std::size_t j) {
    Entry entry;
    if (!sample(i, j, entry.sample)) return std::nullopt;
    entry.residual = entry.sample;
    for (std::size_t r = 0; r < factors_.rank; ++r) entry.residual -= factors_.b[r][j] * factors_.a[r][i];
    return entry;
}

bool CrossBuilder::residual_row(std::size_t j, std::vector<double>& row) {
    row.resize(nodes_);
    for (std::size_t i = 0; i < nodes_; ++i)
        if (!sample(i, j, row[i])) return false;
    for (std::size_t r = 0; r < factors_.rank; ++r) {
        const double scale = factors_.b[r][j];
        const double* a = factors_.a[r].data();
        for (std::size_t i = 0; i < nodes_; ++i) row[i] -= scale * a[i];
    }
    return true;
}

bool CrossBuilder::residual_column(std::size_t i, std::vector<double>& column) {
    column.resize(nodes_);
    for (std::size_t j = 0; j < nodes_; ++j) {
        double value = 0.0;
        if (!sample(i, j, value)) return false;
        for (std::size_t r = 0; r < factors_.rank; ++r) value -= factors_.b[r][j] * factors_.a[r][i];
        column[j] = value;
    }
    return true;
}

void CrossBuilder::add_cross(std::vector<double> row, std::vector<double> column, double pivot) {
    for (double& value : column) value /= pivot;
    factors_.a.push_back(std::move(row));
    factors_.b.push_back(std::move(column));
    ++factors_.rank;
}

bool CrossBuilder::sample(std::size_t i, std::size_t j, double& value) {
    value = f_(node(i), node(j));
    if (!std::isfinite(value)) return false;
    largest_ = std::max(largest_, std::abs(value));
    return true;
}

std::size_t index_of_largest(const std::vector<double>& values, const std::vector<char>& excluded) {
    std::size_t best = values.size();
    double best_abs = -1.0;
    for (std::size_t k = 0; k < values.size(); ++k) {
        if (excluded[k]) continue;
        const double magnitude = std::abs(values[k]);
        if (magnitude > best_abs) {
            best_abs = magnitude;
            best = k;
        }
    }
    return best;
}

}  // namespace pide::solver
