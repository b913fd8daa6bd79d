// The two marches of docs/numerics.md section 3 on a sampled plant (formulas in
// pide/solver/solve.hpp). Tables are (N+1) x (N+1), row-major.
#pragma once

#include <cstddef>
#include <vector>

#include "kink_quadrature.hpp"
#include "sampled_plant.hpp"

namespace pide::solver::detail {

enum class KInflow {
    delayed,  ///< K(x,1) = Fb(x + D2)/D2
    nominal,  ///< Kn(x,1) = \int_x^1 Kn(x,y) c(y) dy - c(x)
};

struct KMarch {
    std::vector<double>
        k_table;  ///< K(x_i, y_j), j >= i, packed by rows (pide/solver/packed_triangle.hpp); row 0 = K(0, y_j) first
                  ///< (without surfaces: row 0 only)
    std::vector<double> f_boundary;  ///< Fb(x_i) (delayed inflow only; zeros for nominal)
    KinkMasses row0_masses;          ///< kink masses of row 0's integrals, so J's level 0 = K(0,.) uses the same rule
};

KMarch march_k(const SampledPlant& plant, KInflow inflow, double state_delay_s, bool surfaces = true);

struct JMarch {
    std::vector<double>
        j_table;  ///< J(n/N, y_j) at [n*(N+1) + j]; rows between march levels interpolated linearly in s
                  ///< (without surfaces: J(1, y_j) only)
    std::vector<double> level_s;       ///< march levels k h/D1, k = 0..floor(N D1), then s = 1
    std::vector<double> j0_levels;     ///< J(level_s[k], 0)
    std::vector<double> gamma_levels;  ///< Gam(level_s[k])
};

JMarch march_j(const SampledPlant& plant, const KMarch& k, double input_delay_s, double state_delay_s,
               bool surfaces = true);

/// Trapezoid rule h [v_0 c_0/2 + sum v_m c_m + v_N c_N/2] over a full row.
double trapezoid_with_c(const SampledPlant& plant, const double* row);

}  // namespace pide::solver::detail
