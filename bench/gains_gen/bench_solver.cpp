// bench_solver - solve time of pide::kernels on the paper's case (ii)
// (c = sin(pi x), f = exp(x + y^2), D1 = 2, D2 = 1), general and separable paths,
// and at N = 1000 with delays off every grid (D1 = sqrt(0.5), D2 = 1.2345678:
// kinks inside cells, the kink masses and the partial step of the J march).
//
// For each N the best (minimum) over repeated solves is reported, as wall
// time and as process CPU time, after one untimed warm-up solve (so the page
// faults of fresh memory are not counted; a cold first solve is reported
// separately). The minimum is the least disturbed sample on a shared machine;
// `load_average_1min` tells how shared it was. The scaling exponent p of
// t ~ N^p is the least-squares slope of log t against log N (CPU times).
// Output: `name = value unit` lines.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <numbers>
#include <vector>

#include "pide/kernels.hpp"

namespace {

using pide::kernels::Plant;
using pide::kernels::SolveOptions;

Plant paper_case_ii() {
    Plant plant;
    plant.c = [](double x) { return std::sin(std::numbers::pi * x); };
    plant.f = [](double x, double y) { return std::exp(x + y * y); };
    plant.input_delay_s = 2.0;
    plant.state_delay_s = 1.0;
    return plant;
}

struct Timing {
    double wall_s = 0.0;
    double cpu_s = 0.0;
};

double cpu_seconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

Timing time_one_solve(const Plant& plant, std::size_t grid, const SolveOptions& options, double& checksum) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    const pide::kernels::KernelSolution solution = pide::kernels::solve(plant, grid, options);
    Timing timing;
    timing.cpu_s = cpu_seconds() - cpu_start;
    timing.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    checksum += solution.j1(0.0);
    return timing;
}

Timing best_timing(const Plant& plant, std::size_t grid, const SolveOptions& options, double& checksum) {
    time_one_solve(plant, grid, options, checksum);
    Timing best{1e300, 1e300};
    double total_s = 0.0;
    for (std::size_t runs = 0; runs < 5 || (total_s < 2.0 && runs < 40); ++runs) {
        const Timing timing = time_one_solve(plant, grid, options, checksum);
        best.wall_s = std::min(best.wall_s, timing.wall_s);
        best.cpu_s = std::min(best.cpu_s, timing.cpu_s);
        total_s += timing.wall_s;
    }
    return best;
}

double load_average() {
    std::ifstream file("/proc/loadavg");
    double load = -1.0;
    file >> load;
    return load;
}

double fitted_exponent(const std::vector<std::size_t>& grids, const std::vector<double>& seconds) {
    double mean_x = 0.0, mean_y = 0.0;
    for (std::size_t k = 0; k < grids.size(); ++k) {
        mean_x += std::log(static_cast<double>(grids[k]));
        mean_y += std::log(seconds[k]);
    }
    mean_x /= static_cast<double>(grids.size());
    mean_y /= static_cast<double>(grids.size());
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t k = 0; k < grids.size(); ++k) {
        const double dx = std::log(static_cast<double>(grids[k])) - mean_x;
        sxy += dx * (std::log(seconds[k]) - mean_y);
        sxx += dx * dx;
    }
    return sxy / sxx;
}

}  // namespace

int main() {
    const Plant plant = paper_case_ii();
    const std::vector<std::size_t> grids = {100, 200, 400, 1000};
    double checksum = 0.0;

    struct Path {
        const char* name;
        SolveOptions options;
    };
    const Path paths[] = {{"general", SolveOptions{false, 1e-12}}, {"low_rank", SolveOptions{true, 1e-12}}};

    std::printf("load_average_1min = %.2f 1\n", load_average());
    {
        const Timing cold = time_one_solve(plant, 1000, paths[1].options, checksum);
        std::printf("solve_low_rank_N1000_cold_wall = %.6g s\n", cold.wall_s);
    }
    std::vector<double> general_s;
    for (const Path& path : paths) {
        std::vector<double> seconds;
        for (std::size_t grid : grids) {
            const Timing best = best_timing(plant, grid, path.options, checksum);
            seconds.push_back(best.cpu_s);
            std::printf("solve_%s_N%zu_wall = %.6g s\n", path.name, grid, best.wall_s);
            std::printf("solve_%s_N%zu_cpu = %.6g s\n", path.name, grid, best.cpu_s);
        }
        std::printf("scaling_exponent_%s = %.3f 1\n", path.name, fitted_exponent(grids, seconds));
        if (general_s.empty()) general_s = seconds;
        else
            for (std::size_t k = 0; k < grids.size(); ++k)
                std::printf("speedup_low_rank_over_general_N%zu = %.3g x\n", grids[k], general_s[k] / seconds[k]);
    }
    Plant off_grid = plant;
    off_grid.input_delay_s = std::sqrt(0.5);
    off_grid.state_delay_s = 1.2345678;
    for (const Path& path : paths) {
        const Timing best = best_timing(off_grid, 1000, path.options, checksum);
        std::printf("solve_%s_offgrid_N1000_cpu = %.6g s\n", path.name, best.cpu_s);
    }
    std::printf("load_average_1min_end = %.2f 1\n", load_average());
    const auto factors = pide::kernels::low_rank_factor(plant.f, 1000, 1e-12);
    std::printf("low_rank_rank_N1000 = %zu 1\n", factors ? factors->rank : 0);
    std::printf("checksum = %.6g 1\n", checksum);
    return 0;
}
