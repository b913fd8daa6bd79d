// bench_plant: plant steps per second, dense vs low-rank kernel, the wall time of
// 10 time units at N = 1000 (paper case (i) plant, open loop), low-rank and dense,
// and at N = 4000 (the default plant grid at the paper's period 0.001) the
// construction (cross approximation checked on the triangle) and 10 time units.
// Prints `name = value unit`; the dense/low-rank ratio is measured in the same run.
#include "pide/sim/plant.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace pide::sim;

PlantModel paper_plant() {
    constexpr double pi = std::numbers::pi;
    return {[](double x) { return std::sin(pi * x); }, [](double x, double y) { return std::exp(x + y * y); }, 1.0,
            2.0};
}

Plant make_plant(std::size_t grid, KernelPath path) {
    constexpr double pi = std::numbers::pi;
    return Plant(
        paper_plant(), grid, [](double x) { return std::sin(2.0 * pi * x); },
        [](double tau) { return std::cos(1.5 * pi * (1.0 + tau / 2.0)); }, path);
}

// Steps per second over at least min_seconds of stepping (after construction).
double steps_per_second(std::size_t grid, KernelPath path, double min_seconds) {
    Plant plant = make_plant(grid, path);
    const auto start = std::chrono::steady_clock::now();
    std::size_t steps = 0;
    double elapsed = 0.0;
    double sink = 0.0;
    while (elapsed < min_seconds) {
        for (int n = 0; n < 200; ++n) plant.step(0.0);
        steps += 200;
        sink += plant.outlet();
        elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if (!std::isfinite(sink)) std::printf("# non-finite state\n");
    return static_cast<double>(steps) / elapsed;
}

}  // namespace

int main() {
    for (std::size_t grid : {400u, 1000u}) {
        const double dense = steps_per_second(grid, KernelPath::dense, 0.5);
        const double low_rank = steps_per_second(grid, KernelPath::low_rank, 0.3);
        std::printf("plant_steps_dense_n%zu = %.0f steps/s\n", grid, dense);
        std::printf("plant_steps_low_rank_n%zu = %.0f steps/s\n", grid, low_rank);
        std::printf("low_rank_speedup_n%zu = %.1f x\n", grid, low_rank / dense);
    }
    const auto start = std::chrono::steady_clock::now();
    Plant plant = make_plant(1000, KernelPath::automatic);
    while (plant.time_s() < 10.0 - 0.5 * plant.step_s()) plant.step(0.0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("ten_time_units_n1000 = %.3f s\n", seconds);
    std::printf("ten_time_units_n1000_rank = %zu\n", plant.kernel_rank());
    const auto setup_start = std::chrono::steady_clock::now();
    Plant fine = make_plant(4000, KernelPath::automatic);
    const double setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();
    std::printf("plant_setup_n4000 = %.3f s\n", setup_seconds);
    std::printf("plant_steps_low_rank_n4000 = %.0f steps/s\n", steps_per_second(4000, KernelPath::low_rank, 0.3));
    const auto fine_start = std::chrono::steady_clock::now();
    while (fine.time_s() < 10.0 - 0.5 * fine.step_s()) fine.step(0.0);
    const double fine_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - fine_start).count();
    std::printf("ten_time_units_n4000 = %.3f s\n", fine_seconds);
    const auto dense_start = std::chrono::steady_clock::now();
    Plant dense = make_plant(1000, KernelPath::dense);
    while (dense.time_s() < 10.0 - 0.5 * dense.step_s()) dense.step(0.0);
    const double dense_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - dense_start).count();
    std::printf("ten_time_units_n1000_dense = %.3f s\n", dense_seconds);
    return 0;
}
