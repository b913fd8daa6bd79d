// pide/gains/observer_grid.hpp - the periods outlet feedback can use.
//
// The outlet observer (pide/solver/outlet_observer.hpp) runs on the grid x_i = i T,
// i = 0..N, with exact transport (one cell per period), and its histories hold the
// delays as whole numbers of periods. So the period must be T = 1/N with
//
//     N = 1/T,  d1 = D1/T,  d2 = D2/T   whole numbers (pide::layout::delay_grid's tolerance)
//     2 <= N <= kLargestObserverGrid
//
// The limit is memory and time: the observer keeps f on (N+1)^2 nodes (two such tables on
// the dense path, 270 MB at the limit), and a non-separable f costs O(N^2) per step of the
// impulse responses (about (16 + 2 D1 + 3 D2) N steps).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace pide::gains {

inline constexpr std::size_t kSmallestObserverGrid = 2;
inline constexpr std::size_t kLargestObserverGrid = 4096;

/// N = 1/T when T, D1 and D2 fit the observer grid (the rules above); nullopt otherwise.
std::optional<std::size_t> observer_grid(double period_s, double input_delay_s, double state_delay_s);

/// The usable periods next to T, as grids N' (T' = 1/N'): `longer` the largest N' < 1/T
/// (the shortest usable period above T), `shorter` the smallest N' > 1/T; nullopt when
/// there is none within kSmallestObserverGrid .. kLargestObserverGrid.
struct NearestObserverGrids {
    std::optional<std::size_t> longer;
    std::optional<std::size_t> shorter;
};
NearestObserverGrids nearest_observer_grids(double period_s, double input_delay_s, double state_delay_s);

/// Why T does not fit (empty when it does): the ratios that are not whole or the grid
/// limit, and the nearest usable periods on both sides, e.g.
/// "1/T = 333.333, D1/T = 333.333 and D2/T = 666.667 must be whole numbers ...; the
/// nearest usable periods are 0.0030303030303030303 (1/330) and 0.0029940119760479044 (1/334)".
std::string observer_grid_problem(double period_s, double input_delay_s, double state_delay_s);

}  // namespace pide::gains
