// pide/sim/plant_grid.hpp - the default plant grid N (step h = 1/N = dt).
//
// The smallest N >= max(minimum, 1/D2, 1/T) such that every sensor y_j = j/(M-1)
// is a plant node ((M-1) divides N) and the period is a whole number of plant
// steps (N T integer), searched up to maximum; failing that, the smallest
// multiple of M-1 above the bound (samples then land on the nearest plant step).
#pragma once

#include <cstddef>

namespace pide::sim {

struct PlantGridChoice {
    std::size_t grid = 0;
    bool period_on_grid = false;  ///< T is a whole number of plant steps
};

PlantGridChoice default_plant_grid(double period_s, std::size_t sensor_count, double state_delay_s,
                                   std::size_t minimum = 400, std::size_t maximum = 4000);

/// Whether T is a whole number of steps of grid N.
bool period_on_grid(double period_s, std::size_t grid);

}  // namespace pide::sim
