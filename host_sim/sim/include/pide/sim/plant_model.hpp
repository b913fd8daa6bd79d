// pide/sim/plant_model.hpp - the plant the simulator integrates (docs/numerics.md section 1):
//
//     u_t(x,t) = -u_x(x,t) + c(x) u(1, t - D2) + \int_x^1 f(x,y) u(y,t) dy,   x in [0,1]
//     u(0,t)   = U(t - D1)
//
// The delays here are the TRUE plant delays; a controller may assume others.
#pragma once

#include <functional>

namespace pide::sim {

struct PlantModel {
    std::function<double(double)> c;          ///< c(x), state-delay coefficient
    std::function<double(double, double)> f;  ///< f(x, y), integral kernel (used for y >= x)
    double input_delay_s = 1.0;               ///< D1 [s] (> 0)
    double state_delay_s = 1.0;               ///< D2 [s] (> 0)
};

}  // namespace pide::sim
