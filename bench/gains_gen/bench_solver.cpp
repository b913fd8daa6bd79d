// bench_solver - solve time of pide::solver on the paper's case (ii)
// (c = sin(pi x), f = exp(x + y^2), D1 = 2, D2 = 1), general and separable paths,
// and at N = 1000 with delays off every grid (D1 = sqrt(0.5), D2 = 1.2345678:
// kinks inside cells, the kink masses and the partial step of the J march).
//
// For each N the best (minimum) over at least 5 repeated solves is reported, as wall
// time and as process CPU time (and the median CPU time), after one untimed warm-up solve (so the page
// faults of fresh memory are not counted; a cold first solve is reported
// separately). The minimum is the least disturbed sample on a shared machine;
// `load_average_1min` tells how shared it was. The scaling exponent p of
// t ~ N^p is the least-squares slope of log t against log N (CPU times).
// Then the general path at N = 2000 against N = 1000 (exponent between them),
// and two smooth kernels of numerical rank above 8 (exp(xy), exp(-4 (y-x)^2))
// at N = 1000 on the low-rank path against the general path.
// Output: `name = value unit` lines.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <numbers>
#include <vector>

#include "pide/solver.hpp"

namespace {

using pide::solver::Plant;
using pide::solver::SolveOptions;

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
    double cpu_median_s = 0.0;  ///< best_timing() only
};

double cpu_seconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

Timing time_one_solve(const Plant& plant, std::size_t grid, const SolveOptions& options, double& checksum) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    const pide::solver::KernelSolution solution = pide::solver::solve(plant, grid, options);
    Timing timing;
    timing.cpu_s = cpu_seconds() - cpu_start;
    timing.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    checksum += solution.j1(0.0);
    return timing;
}

Timing best_timing(const Plant& plant, std::size_t grid, const SolveOptions& options, double& checksum) {
    time_one_solve(plant, grid, options, checksum);
    Timing best{1e300, 1e300, 0.0};
    double total_s = 0.0;
    std::vector<double> cpu;
    for (std::size_t runs = 0; runs < 5 || (total_s < 2.0 && runs < 40); ++runs) {
        const Timing timing = time_one_solve(plant, grid, options, checksum);
        best.wall_s = std::min(best.wall_s, timing.wall_s);
        best.cpu_s = std::min(best.cpu_s, timing.cpu_s);
        cpu.push_back(timing.cpu_s);
        total_s += timing.wall_s;
    }
    std::sort(cpu.begin(), cpu.end());
    best.cpu_median_s = cpu[cpu.size() / 2];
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
            std::printf("solve_%s_N%zu_cpu_median = %.6g s\n", path.name, grid, best.cpu_median_s);
        }
        std::printf("scaling_exponent_%s = %.3f 1\n", path.name, fitted_exponent(grids, seconds));
        if (general_s.empty())
            general_s = seconds;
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
    // Past the memory wall: the general path at N = 2000 against N = 1000 (same run).
    {
        const Timing n1000 = best_timing(plant, 1000, paths[0].options, checksum);
        const Timing n2000 = best_timing(plant, 2000, paths[0].options, checksum);
        std::printf("solve_general_N2000_wall = %.6g s\n", n2000.wall_s);
        std::printf("solve_general_N2000_cpu = %.6g s\n", n2000.cpu_s);
        std::printf("solve_general_N2000_cpu_median = %.6g s\n", n2000.cpu_median_s);
        std::printf("solve_general_N1000_cpu_median = %.6g s\n", n1000.cpu_median_s);
        std::printf("scaling_exponent_general_N1000_to_N2000 = %.3f 1\n", std::log2(n2000.cpu_s / n1000.cpu_s));
    }
    // Smooth f of numerical rank above 8: low-rank path (rank by tolerance) against the general path.
    {
        struct Smooth {
            const char* name;
            double (*f)(double, double);
        };
        const Smooth smooth[] = {{"exp_xy", [](double x, double y) { return std::exp(x * y); }},
                                 {"gaussian", [](double x, double y) { return std::exp(-4.0 * (y - x) * (y - x)); }}};
        for (const Smooth& kernel : smooth) {
            Plant smooth_plant = plant;
            smooth_plant.f = kernel.f;
            const Timing general = best_timing(smooth_plant, 1000, paths[0].options, checksum);
            const Timing low_rank = best_timing(smooth_plant, 1000, paths[1].options, checksum);
            const pide::solver::KernelSolution solution = pide::solver::solve(smooth_plant, 1000, paths[1].options);
            std::printf("smooth_%s_rank_N1000 = %zu 1\n", kernel.name, solution.rank());
            std::printf("smooth_%s_f_relative_error_N1000 = %.3g 1\n", kernel.name, solution.approximation_error());
            std::printf("solve_smooth_%s_low_rank_N1000_wall = %.6g s\n", kernel.name, low_rank.wall_s);
            std::printf("solve_smooth_%s_low_rank_N1000_cpu = %.6g s\n", kernel.name, low_rank.cpu_s);
            std::printf("solve_smooth_%s_low_rank_N1000_cpu_median = %.6g s\n", kernel.name, low_rank.cpu_median_s);
            std::printf("solve_smooth_%s_general_N1000_cpu = %.6g s\n", kernel.name, general.cpu_s);
            std::printf("speedup_smooth_%s_low_rank_over_general_N1000 = %.3g x\n", kernel.name,
                        general.cpu_s / low_rank.cpu_s);
        }
    }
    std::printf("load_average_1min_end = %.2f 1\n", load_average());
    const auto factors = pide::solver::cross_approximation(plant.f, 1000, 1e-12);
    std::printf("low_rank_rank_N1000 = %zu 1\n", factors ? factors->rank : 0);
    std::printf("checksum = %.6g 1\n", checksum);
    return 0;
}
