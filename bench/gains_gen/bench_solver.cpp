// bench_solver - solve time of pide::kernels on the paper's case (ii)
// (c = sin(pi x), f = exp(x + y^2), D1 = 2, D2 = 1), general and separable paths.
//
// For each N the median over repeated solves is reported (after one untimed
// warm-up solve, so page faults of fresh memory are not counted; the first,
// cold solve is reported separately). The scaling exponent p of t ~ N^p is the
// least-squares slope of log t against log N over the grids measured.
// Output: `name = value unit` lines.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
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

double seconds_of_one_solve(const Plant& plant, std::size_t grid, const SolveOptions& options, double& checksum) {
    const auto start = std::chrono::steady_clock::now();
    const pide::kernels::KernelSolution solution = pide::kernels::solve(plant, grid, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    checksum += solution.j1(0.0);
    return seconds;
}

double median_seconds(const Plant& plant, std::size_t grid, const SolveOptions& options, double& checksum) {
    seconds_of_one_solve(plant, grid, options, checksum);
    std::vector<double> samples;
    double total_s = 0.0;
    while (samples.size() < 3 || (total_s < 1.0 && samples.size() < 25)) {
        samples.push_back(seconds_of_one_solve(plant, grid, options, checksum));
        total_s += samples.back();
    }
    std::sort(samples.begin(), samples.end());
    return samples[samples.size() / 2];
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

    {
        const double cold_s = seconds_of_one_solve(plant, 1000, paths[0].options, checksum);
        std::printf("solve_general_N1000_cold = %.6g s\n", cold_s);
    }
    std::vector<double> general_s;
    for (const Path& path : paths) {
        std::vector<double> seconds;
        for (std::size_t grid : grids) {
            seconds.push_back(median_seconds(plant, grid, path.options, checksum));
            std::printf("solve_%s_N%zu = %.6g s\n", path.name, grid, seconds.back());
        }
        std::printf("scaling_exponent_%s = %.3f 1\n", path.name, fitted_exponent(grids, seconds));
        if (general_s.empty()) general_s = seconds;
        else
            for (std::size_t k = 0; k < grids.size(); ++k)
                std::printf("speedup_low_rank_over_general_N%zu = %.3g x\n", grids[k], general_s[k] / seconds[k]);
    }
    const auto factors = pide::kernels::low_rank_factor(plant.f, 1000, 1e-12);
    std::printf("low_rank_rank_N1000 = %zu 1\n", factors ? factors->rank : 0);
    std::printf("checksum = %.6g 1\n", checksum);
    return 0;
}
