#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "pide/kernels/solve.hpp"

namespace pide::kernels {
namespace {

constexpr std::size_t kFirstGrid = 40;

/// max |fine - coarse| / ((N_fine/N_coarse)^2 - 1) over the coarse nodes of
/// the three tables, relative to the fine solution's max_abs.
double richardson_estimate(const KernelSolution& fine, const KernelSolution& coarse) {
    const std::size_t coarse_grid = coarse.grid();
    double difference = 0.0;
    for (std::size_t i = 0; i <= coarse_grid; ++i) {
        const double at = static_cast<double>(i) / static_cast<double>(coarse_grid);
        difference = std::max({difference, std::abs(fine.j1(at) - coarse.j1(at)), std::abs(fine.j0(at) - coarse.j0(at)),
                               std::abs(fine.g1(at) - coarse.g1(at))});
    }
    const double ratio = static_cast<double>(fine.grid()) / static_cast<double>(coarse_grid);
    if (ratio <= 1.0) return std::numeric_limits<double>::infinity();  // no coarser grid to compare with
    const double scale = fine.max_abs() > 0.0 ? fine.max_abs() : 1.0;
    return difference / (ratio * ratio - 1.0) / scale;
}

AutoSolve make_result(KernelSolution fine, const KernelSolution& coarse, double tolerance, double seconds) {
    const double estimate = richardson_estimate(fine, coarse);
    const std::size_t grid = fine.grid();
    const double max_abs = fine.max_abs();
    const std::size_t rank = fine.rank();
    // A non-finite estimate never counts as reached.
    const bool reached = estimate <= tolerance;
    return AutoSolve{std::move(fine), grid, estimate, max_abs, seconds, rank, reached};
}

}  // namespace

AutoSolve solve_auto(const Plant& plant, const AutoOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    if (options.grid) {
        const std::size_t grid = *options.grid;
        KernelSolution coarse = solve(plant, std::max<std::size_t>(grid / 2, 4), options.solve);
        KernelSolution fine = solve(plant, grid, options.solve);
        return make_result(std::move(fine), coarse, options.relative_tolerance, elapsed());
    }

    const std::size_t cap = std::max<std::size_t>(options.max_grid, 8);
    const std::size_t first = std::min(kFirstGrid, cap);
    KernelSolution coarse = solve(plant, first / 2, options.solve);
    KernelSolution fine = solve(plant, first, options.solve);
    for (;;) {
        const double estimate = richardson_estimate(fine, coarse);
        // A non-finite kernel does not get better on a finer grid.
        if (!(estimate > options.relative_tolerance) || fine.grid() >= cap || !fine.all_finite()) break;
        const std::size_t next = std::min(2 * fine.grid(), cap);
        coarse = std::move(fine);
        fine = solve(plant, next, options.solve);
    }
    return make_result(std::move(fine), coarse, options.relative_tolerance, elapsed());
}

}  // namespace pide::kernels
