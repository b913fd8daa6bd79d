#include "pide/sim/plant_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pide::sim {

bool period_on_grid(double period_s, std::size_t grid) {
    const double steps = period_s * static_cast<double>(grid);
    return steps >= 1.0 - 1e-9 && std::fabs(steps - std::round(steps)) < 1e-9 * std::max(1.0, steps);
}

PlantGridChoice default_plant_grid(double period_s, std::size_t sensor_count, double state_delay_s,
                                   std::size_t minimum, std::size_t maximum) {
    if (sensor_count < 2 || !(period_s > 0.0) || !(state_delay_s > 0.0))
        throw std::invalid_argument("default_plant_grid: needs >= 2 sensors, period > 0 and D2 > 0");
    const std::size_t gaps = sensor_count - 1;
    const double bound = std::max({static_cast<double>(minimum), 1.0 / state_delay_s, 1.0 / period_s});
    const auto first = static_cast<std::size_t>(std::ceil(bound / static_cast<double>(gaps) - 1e-9)) * gaps;
    for (std::size_t grid = first; grid <= maximum; grid += gaps)
        if (period_on_grid(period_s, grid)) return {grid, true};
    return {first, false};
}

}  // namespace pide::sim
