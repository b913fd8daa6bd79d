// pide/solver/plant.hpp - the plant the kernels are solved for.
//
//     u_t(x,t) = -u_x(x,t) + c(x) u(1, t - D2) + \int_x^1 f(x,y) u(y,t) dy,  x in [0,1]
//     u(0,t)   = U(t - D1)
//
// c and f are evaluated only at the solver's grid nodes (x_i = i/N). The
// kernels are continuous when c(0) = c(1) = 0; the solver does not enforce it.
#pragma once

#include <functional>

namespace pide::solver {

struct Plant {
    std::function<double(double)> c;          ///< in-domain coefficient of the delayed outlet u(1, t - D2)
    std::function<double(double, double)> f;  ///< Volterra kernel f(x, y), used for x <= y
    double input_delay_s = 1.0;               ///< D1 > 0 [s]
    double state_delay_s = 2.0;               ///< D2 > 0 [s]
};

}  // namespace pide::solver
