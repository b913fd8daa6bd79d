// Plants and table helpers shared by the solver tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "pide/solver.hpp"

namespace solver_test {

inline pide::solver::Plant paper_plant(double input_delay_s, double state_delay_s) {
    pide::solver::Plant plant;
    plant.c = [](double x) { return std::sin(std::numbers::pi * x); };
    plant.f = [](double x, double y) { return std::exp(x + y * y); };
    plant.input_delay_s = input_delay_s;
    plant.state_delay_s = state_delay_s;
    return plant;
}

/// A smooth plant whose f is not separable (rank well above 8 at 1e-12).
inline pide::solver::Plant wavy_plant(double input_delay_s, double state_delay_s) {
    pide::solver::Plant plant;
    plant.c = [](double x) { return 1.5 * x * (1.0 - x) * (1.0 + x); };
    plant.f = [](double x, double y) { return 0.8 / (1.0 + 2.0 * (x - y) * (x - y)) + 0.3 * std::sin(3.0 * x * y); };
    plant.input_delay_s = input_delay_s;
    plant.state_delay_s = state_delay_s;
    return plant;
}

/// A plant whose kernels have no kinks: c'(0) = c'(1) = 0, f(x,1) = 0 and
/// f(0,y) = 0 make the boundary data of K and J compatible to first order at
/// the corners and at the branch switch of G(s,1) at s = D2/D1 (otherwise kinks
/// travel along characteristics and limit pointwise convergence).
inline pide::solver::Plant smooth_plant(double input_delay_s, double state_delay_s) {
    pide::solver::Plant plant;
    plant.c = [](double x) {
        const double s = std::sin(std::numbers::pi * x);
        return 2.0 * s * s;
    };
    plant.f = [](double x, double y) { return x * (1.0 - y) * (1.0 + x) * (std::cos(x + 2.0 * y) + y + 1.0); };
    plant.input_delay_s = input_delay_s;
    plant.state_delay_s = state_delay_s;
    return plant;
}

/// J(1,y) and G(1,y) at y = k/intervals, k = 0..intervals, and J(s,0) at the
/// J-march levels of a grid of `intervals` (s = k/(intervals D1)), which are
/// levels of every grid 2^m intervals as well: no table interpolation.
struct TableSamples {
    std::vector<double> j1, j0, g1;
};

inline TableSamples table_samples(const pide::solver::KernelSolution& solution, std::size_t intervals) {
    TableSamples samples;
    for (std::size_t k = 0; k <= intervals; ++k) {
        const double at = static_cast<double>(k) / static_cast<double>(intervals);
        samples.j1.push_back(solution.j1(at));
        samples.g1.push_back(solution.g1(at));
    }
    const double level_count = static_cast<double>(intervals) * solution.input_delay_s();
    for (std::size_t k = 0; static_cast<double>(k) <= level_count + 1e-9; ++k)
        samples.j0.push_back(solution.j0(static_cast<double>(k) / level_count));
    return samples;
}

inline double max_difference(const TableSamples& a, const TableSamples& b) {
    double largest = 0.0;
    for (std::size_t k = 0; k < a.j1.size(); ++k)
        largest = std::max({largest, std::abs(a.j1[k] - b.j1[k]), std::abs(a.g1[k] - b.g1[k])});
    for (std::size_t k = 0; k < a.j0.size(); ++k) largest = std::max(largest, std::abs(a.j0[k] - b.j0[k]));
    return largest;
}

}  // namespace solver_test
