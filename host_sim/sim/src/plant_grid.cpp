#include "pide/sim/plant_grid.hpp"

#include "pide/gains/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace pide::sim {

namespace {

void check_inputs(double period_s, std::size_t sensor_count, double state_delay_s) {
    if (sensor_count < 2 || !(period_s > 0.0) || !(state_delay_s > 0.0) || !std::isfinite(period_s) ||
        !std::isfinite(state_delay_s))
        throw std::invalid_argument("plant grid: needs >= 2 sensors, a finite period > 0 and D2 > 0");
}

bool fine_enough(double period_s, double state_delay_s, std::size_t grid) {
    const double h = 1.0 / static_cast<double>(grid);
    return h <= state_delay_s * (1.0 + 1e-12) && h <= period_s * (1.0 + 1e-9);
}

/// Every usable grid, in increasing order.
std::vector<std::size_t> usable_grids(double period_s, std::size_t sensor_count, double state_delay_s) {
    std::vector<std::size_t> grids;
    const std::size_t gaps = sensor_count - 1;
    for (std::size_t grid = gaps; grid <= kMaxPlantGrid; grid += gaps)
        if (period_on_grid(period_s, grid) && fine_enough(period_s, state_delay_s, grid)) grids.push_back(grid);
    return grids;
}

}  // namespace

bool period_on_grid(double period_s, std::size_t grid) {
    const double steps = period_s * static_cast<double>(grid);
    return steps >= 1.0 - 1e-9 && std::fabs(steps - std::round(steps)) < 1e-9 * std::max(1.0, steps);
}

PlantGridChoice default_plant_grid(double period_s, std::size_t sensor_count, double state_delay_s) {
    check_inputs(period_s, sensor_count, state_delay_s);
    const std::size_t gaps = sensor_count - 1;
    const double bound = std::max(
        {static_cast<double>(kMinPlantGrid), 1.0 / state_delay_s, static_cast<double>(kMinStepsPerPeriod) / period_s});
    if (!(bound <= static_cast<double>(kMaxPlantGrid)))
        throw std::invalid_argument("plant grid: period " + pide::gains::shortest_decimal(period_s) + " and D2 " +
                                    pide::gains::shortest_decimal(state_delay_s) +
                                    " need a plant grid above the largest, " + std::to_string(kMaxPlantGrid));
    const auto first = static_cast<std::size_t>(std::ceil(bound / static_cast<double>(gaps) - 1e-9)) * gaps;
    for (std::size_t grid = first; grid <= kMaxPlantGrid; grid += gaps)
        if (period_on_grid(period_s, grid)) return {grid, true};
    if (first > kMaxPlantGrid)
        throw std::invalid_argument("plant grid: " + std::to_string(sensor_count) +
                                    " sensors on nodes need a plant grid above the largest, " +
                                    std::to_string(kMaxPlantGrid));
    return {first, false};
}

std::string usable_grids_text(double period_s, std::size_t sensor_count, double state_delay_s) {
    check_inputs(period_s, sensor_count, state_delay_s);
    const std::vector<std::size_t> grids = usable_grids(period_s, sensor_count, state_delay_s);
    if (grids.empty()) return "none up to " + std::to_string(kMaxPlantGrid);
    std::string text;
    for (std::size_t k = 0; k < grids.size() && k < 4; ++k) text += (k ? ", " : "") + std::to_string(grids[k]);
    if (grids.size() > 4) text += ", ... " + std::to_string(grids.back());
    if (grids.size() > 1) text += " (every " + std::to_string(grids[1] - grids[0]) + ")";
    return text;
}

void check_plant_grid(double period_s, std::size_t sensor_count, double state_delay_s, std::size_t grid) {
    check_inputs(period_s, sensor_count, state_delay_s);
    const std::size_t gaps = sensor_count - 1;
    std::string why;
    if (grid < 2 || grid > kMaxPlantGrid) {
        why = "is outside 2.." + std::to_string(kMaxPlantGrid);
    } else if (grid % gaps != 0) {
        why = "puts the " + std::to_string(sensor_count) + " sensors off the plant nodes (needs a multiple of " +
              std::to_string(gaps) + ")";
    } else if (!fine_enough(period_s, state_delay_s, grid)) {
        why = "has a step 1/" + std::to_string(grid) + " longer than the period or D2";
    } else if (!period_on_grid(period_s, grid) && !usable_grids(period_s, sensor_count, state_delay_s).empty()) {
        why = "makes the period " + pide::gains::shortest_decimal(period_s) + " a fractional number of plant steps (" +
              pide::gains::shortest_decimal(period_s * static_cast<double>(grid)) + "), so the samples would jitter";
    } else {
        return;
    }
    std::string usable = "; usable grids: " + usable_grids_text(period_s, sensor_count, state_delay_s);
    try {
        usable += ", default " + std::to_string(default_plant_grid(period_s, sensor_count, state_delay_s).grid);
    } catch (const std::invalid_argument&) {}
    throw std::invalid_argument("plant grid " + std::to_string(grid) + " " + why + usable);
}

}  // namespace pide::sim
