// pide/sim/nominal_law.hpp - the delay-free backstepping law (the paper's "uncompensated"):
//
//     U(t_k) = \int_0^1 Kn(0, y) u(y, t_k) dy  ~  sum_j w_j Kn(0, y_j) s_j
//
// trapezoid weights w_j on the M sensors, Kn from pide::solver::nominal_gain on
// a solver grid that has the sensors as nodes.
#pragma once

#include "pide/solver/plant.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace pide::sim {

class NominalLaw {
public:
    NominalLaw(const pide::solver::Plant& plant, std::size_t sensor_count, std::size_t min_solver_grid = 200);
    double operator()(std::span<const double> samples) const;
    /// Kn(0, y_j) at the sensors.
    const std::vector<double>& gains() const { return gains_; }

private:
    std::vector<double> gains_;
    std::vector<double> coefficients_;  ///< w_j Kn(0, y_j)
};

}  // namespace pide::sim
