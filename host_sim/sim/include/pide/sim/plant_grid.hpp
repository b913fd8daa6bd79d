// pide/sim/plant_grid.hpp - the plant grid N (step h = 1/N = dt) of a loop.
//
// Usable grids: every sensor y_j = j/(M-1) is a node ((M-1) divides N), the period
// is a whole number of plant steps (N T an integer >= 1), h <= D2, and
// N <= kMaxPlantGrid. The default is the smallest usable N with N >= 400 and
// N T >= kMinStepsPerPeriod, so the plant resolves the zero-order hold on a grid
// of its own: with N T = 1 the plant's trapezoid rule along the characteristics
// and the controller's reconstruction share their nodes and their errors
// cancel (docs/numerics.md section 6).
// When no usable grid exists (T = 0.00903 needs N = 100000), the default is the
// smallest multiple of M-1 above max(400, kMinStepsPerPeriod/T, 1/D2); samples
// then land on the nearest plant step (period_on_grid = false, reported), or on
// the step before when a true D1 below half a step needs them earlier (closed_loop.hpp).
#pragma once

#include <cstddef>
#include <string>

namespace pide::sim {

inline constexpr std::size_t kMinPlantGrid = 400;
inline constexpr std::size_t kMinStepsPerPeriod = 4;
inline constexpr std::size_t kMaxPlantGrid = 16000;
/// A kernel that is not low-rank is stored as a triangle: 144 MB at N = 6000.
inline constexpr std::size_t kMaxDensePlantGrid = 6000;

struct PlantGridChoice {
    std::size_t grid = 0;
    bool period_on_grid = false;  ///< T is a whole number of plant steps
};

/// Throws std::invalid_argument when even kMaxPlantGrid cannot satisfy the bound.
PlantGridChoice default_plant_grid(double period_s, std::size_t sensor_count, double state_delay_s);

/// Whether T is a whole number (>= 1) of steps of grid N.
bool period_on_grid(double period_s, std::size_t grid);

/// Throws std::invalid_argument, naming the usable grids, unless grid is usable
/// (or, when no grid is, has the sensors on nodes, h <= min(T, D2) and N <= kMaxPlantGrid).
void check_plant_grid(double period_s, std::size_t sensor_count, double state_delay_s, std::size_t grid);

/// "1000, 2000, 3000, ... 16000 (every 1000)": the usable grids, for messages.
std::string usable_grids_text(double period_s, std::size_t sensor_count, double state_delay_s);

}  // namespace pide::sim
