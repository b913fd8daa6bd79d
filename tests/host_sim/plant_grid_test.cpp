// The default plant grid: sensors on nodes, whole plant steps per period, fine enough for D2.
#include "pide/sim/plant_grid.hpp"

#include <doctest/doctest.h>

#include <cstddef>
#include <initializer_list>

using pide::sim::default_plant_grid;
using pide::sim::period_on_grid;

TEST_CASE("sim: default plant grid puts sensors on nodes and the period on whole steps") {
    CHECK(default_plant_grid(0.01, 101, 1.0).grid == 400);   // 4 steps per period
    CHECK(default_plant_grid(0.001, 101, 1.0).grid == 1000); // 1 step per period
    CHECK(default_plant_grid(0.003, 101, 1.0).grid == 1000); // 3 steps per period
    CHECK(default_plant_grid(0.005, 51, 2.0).grid == 400);
    CHECK(default_plant_grid(0.04, 26, 2.0).grid == 400);
    CHECK(default_plant_grid(0.01, 101, 0.0015).grid == 700);  // h <= D2
    struct Case {
        double period;
        std::size_t sensors;
    };
    for (const Case& c : {Case{0.01, 101}, Case{0.003, 101}, Case{0.02, 51}}) {
        const double period = c.period;
        const std::size_t sensors = c.sensors;
        const auto choice = default_plant_grid(period, sensors, 1.0);
        CHECK(choice.period_on_grid);
        CHECK(choice.grid % (sensors - 1) == 0);
        CHECK(period_on_grid(period, choice.grid));
    }
    const auto fallback = default_plant_grid(0.0007, 101, 1.0);  // would need N = 10000
    CHECK_FALSE(fallback.period_on_grid);
    CHECK(fallback.grid == 1500);
    CHECK_FALSE(period_on_grid(0.0007, 1500));
}
