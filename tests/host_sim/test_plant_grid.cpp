// The plant grid: sensors on nodes, whole plant steps per period, at least four
// of them by default (docs/numerics.md section 6), fine enough for D2; user grids
// that would break that are refused with the usable ones named.
#include "pide/sim/plant_grid.hpp"

#include <doctest/doctest.h>

#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>

using pide::sim::check_plant_grid;
using pide::sim::default_plant_grid;
using pide::sim::period_on_grid;

TEST_CASE("sim: default plant grid puts sensors on nodes and the period on whole steps") {
    CHECK(default_plant_grid(0.01, 101, 1.0).grid == 400);    // 4 steps per period
    CHECK(default_plant_grid(0.001, 101, 1.0).grid == 4000);  // the paper's period: 4 steps, not 1
    CHECK(default_plant_grid(0.003, 101, 1.0).grid == 2000);  // 6 steps (1400 would be 4.2)
    CHECK(default_plant_grid(0.005, 51, 2.0).grid == 800);
    CHECK(default_plant_grid(0.04, 26, 2.0).grid == 400);
    CHECK(default_plant_grid(0.01, 101, 0.0015).grid == 700);   // h <= D2
    CHECK(default_plant_grid(0.0007, 101, 1.0).grid == 10000);  // 7 steps
    struct Case {
        double period;
        std::size_t sensors;
    };
    for (const Case& c : {Case{0.01, 101}, Case{0.003, 101}, Case{0.02, 51}, Case{0.001, 101}}) {
        const auto choice = default_plant_grid(c.period, c.sensors, 1.0);
        CHECK(choice.period_on_grid);
        CHECK(choice.grid % (c.sensors - 1) == 0);
        CHECK(period_on_grid(c.period, choice.grid));
        CHECK(c.period * static_cast<double>(choice.grid) >= pide::sim::kMinStepsPerPeriod - 1e-9);
    }
    const auto fallback = default_plant_grid(0.00903, 101, 1.0);  // would need N = 100000
    CHECK_FALSE(fallback.period_on_grid);
    CHECK(fallback.grid == 500);
    CHECK_THROWS_AS(default_plant_grid(1e-5, 101, 1.0), std::invalid_argument);  // above kMaxPlantGrid
}

TEST_CASE("sim: a plant grid off the sensors or the period is refused, naming the usable grids") {
    CHECK_NOTHROW(check_plant_grid(0.001, 101, 1.0, 1000));
    CHECK_NOTHROW(check_plant_grid(0.001, 101, 1.0, 4000));
    try {
        check_plant_grid(0.001, 101, 1.0, 1001);
        FAIL("1001 accepted");
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        CHECK(message.find("sensors off the plant nodes") != std::string::npos);
        CHECK(message.find("usable grids: 1000, 2000, 3000, 4000, ... 16000 (every 1000), default 4000") !=
              std::string::npos);
    }
    CHECK_THROWS_AS(check_plant_grid(0.001, 101, 1.0, 1500), std::invalid_argument);   // 1.5 steps per period
    CHECK_THROWS_AS(check_plant_grid(0.001, 101, 1.0, 500), std::invalid_argument);    // step longer than T
    CHECK_THROWS_AS(check_plant_grid(0.001, 101, 1.0, 20000), std::invalid_argument);  // above kMaxPlantGrid
    // No grid fits 0.00903: any grid with the sensors on nodes and h <= T is usable (samples jitter).
    CHECK_NOTHROW(check_plant_grid(0.00903, 101, 1.0, 500));
    CHECK_THROWS_AS(check_plant_grid(0.00903, 101, 1.0, 450), std::invalid_argument);
}
