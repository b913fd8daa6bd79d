#include "pide/gains/observer_grid.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "pide/gains/number_format.hpp"
#include "pide/layout.hpp"

namespace pide::gains {

namespace {

bool whole_and_positive(double value, double period_s) { return pide::layout::whole_periods(value, period_s) >= 1; }

bool fits(double period_s, double input_delay_s, double state_delay_s) {
    return whole_and_positive(1.0, period_s) && whole_and_positive(input_delay_s, period_s) &&
           whole_and_positive(state_delay_s, period_s);
}

bool grid_fits(std::size_t grid, double input_delay_s, double state_delay_s) {
    return fits(1.0 / static_cast<double>(grid), input_delay_s, state_delay_s);
}

std::string six_significant(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::string period_of(std::size_t grid) {
    return shortest_decimal(1.0 / static_cast<double>(grid)) + " (1/" + std::to_string(grid) + ")";
}

}  // namespace

std::optional<std::size_t> observer_grid(double period_s, double input_delay_s, double state_delay_s) {
    if (!(period_s > 0.0) || !std::isfinite(period_s) || !fits(period_s, input_delay_s, state_delay_s))
        return std::nullopt;
    const std::size_t grid = pide::layout::delay_grid(1.0, period_s).whole_lags;
    if (grid < kSmallestObserverGrid || grid > kLargestObserverGrid) return std::nullopt;
    return grid;
}

NearestObserverGrids nearest_observer_grids(double period_s, double input_delay_s, double state_delay_s) {
    NearestObserverGrids nearest;
    if (!(period_s > 0.0) || !std::isfinite(period_s)) return nearest;
    const double ratio = 1.0 / period_s;
    // Below 1/T (longer periods), nearest first.
    const double below = std::floor(ratio);
    for (double n = std::fmin(below, static_cast<double>(kLargestObserverGrid)); n >= kSmallestObserverGrid; --n) {
        const auto grid = static_cast<std::size_t>(n);
        if (static_cast<double>(grid) < ratio && grid_fits(grid, input_delay_s, state_delay_s)) {
            nearest.longer = grid;
            break;
        }
    }
    // Above 1/T (shorter periods), nearest first.
    for (double n = std::fmax(std::ceil(ratio), static_cast<double>(kSmallestObserverGrid));
         n <= static_cast<double>(kLargestObserverGrid); ++n) {
        const auto grid = static_cast<std::size_t>(n);
        if (static_cast<double>(grid) > ratio && grid_fits(grid, input_delay_s, state_delay_s)) {
            nearest.shorter = grid;
            break;
        }
    }
    return nearest;
}

std::string observer_grid_problem(double period_s, double input_delay_s, double state_delay_s) {
    if (observer_grid(period_s, input_delay_s, state_delay_s)) return {};
    std::string what;
    const double ratio = 1.0 / period_s;
    if (fits(period_s, input_delay_s, state_delay_s)) {
        what = "1/T = " + six_significant(ratio) + " is outside " + std::to_string(kSmallestObserverGrid) + " .. " +
               std::to_string(kLargestObserverGrid) +
               ", the observer grids gains_gen solves (the observer keeps f on (1/T + 1)^2 nodes)";
    } else {
        std::vector<std::string> broken;
        if (!whole_and_positive(1.0, period_s)) broken.push_back("1/T = " + six_significant(ratio));
        if (!whole_and_positive(input_delay_s, period_s))
            broken.push_back("D1/T = " + six_significant(input_delay_s / period_s));
        if (!whole_and_positive(state_delay_s, period_s))
            broken.push_back("D2/T = " + six_significant(state_delay_s / period_s));
        for (std::size_t i = 0; i < broken.size(); ++i)
            what += (i == 0 ? "" : i + 1 == broken.size() ? " and " : ", ") + broken[i];
        what += std::string(broken.size() == 1 ? " is not a whole number" : " are not whole numbers") +
                ": feedback = outlet runs its observer on the grid x_i = i T with exact transport, so 1/T, D1/T "
                "and D2/T must all be whole (to 1e-9)";
    }
    const NearestObserverGrids nearest = nearest_observer_grids(period_s, input_delay_s, state_delay_s);
    if (nearest.longer && nearest.shorter)
        what +=
            "; the nearest usable periods are " + period_of(*nearest.longer) + " and " + period_of(*nearest.shorter);
    else if (nearest.longer || nearest.shorter)
        what += "; the nearest usable period is " + period_of(nearest.longer ? *nearest.longer : *nearest.shorter);
    else
        what += "; no period 1/N with N in " + std::to_string(kSmallestObserverGrid) + " .. " +
                std::to_string(kLargestObserverGrid) + " puts D1 and D2 on whole periods";
    return what;
}

}  // namespace pide::gains
