#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "pide/kernels/solve.hpp"

namespace pide::kernels {
namespace {

constexpr std::size_t kFirstGrid = 40;
constexpr double kWholeSlack = 1e-9;  // relative, for N D whole

/// max |fine - coarse| / ((N_fine/N_coarse)^2 - 1) relative to the fine
/// solution's max_abs, over the three tables j1(y), g1(y), j0(s) as read by the
/// controller (interpolated), at the fine nodes and the fine cell midpoints
/// t = k/(2 N_fine): kinks between coarse nodes are seen.
double richardson_estimate(const KernelSolution& fine, const KernelSolution& coarse) {
    const double ratio = static_cast<double>(fine.grid()) / static_cast<double>(coarse.grid());
    if (ratio <= 1.0) return std::numeric_limits<double>::infinity();  // no coarser grid to compare with
    const std::size_t points = 2 * fine.grid();
    double difference = 0.0;
    for (std::size_t k = 0; k <= points; ++k) {
        const double at = static_cast<double>(k) / static_cast<double>(points);
        difference = std::max({difference, std::abs(fine.j1(at) - coarse.j1(at)), std::abs(fine.j0(at) - coarse.j0(at)),
                               std::abs(fine.g1(at) - coarse.g1(at))});
    }
    const double scale = fine.max_abs() > 0.0 ? fine.max_abs() : 1.0;
    return difference / (ratio * ratio - 1.0) / scale;
}

/// Smallest b <= limit with b D1 and b D2 whole (kinks of J and G from the
/// corners and the G branch switch then fall on nodes of every multiple of b);
/// 0 when there is none.
std::size_t aligned_base(double input_delay_s, double state_delay_s, std::size_t limit) {
    auto whole = [](double value) { return std::abs(value - std::round(value)) <= kWholeSlack * std::max(1.0, value); };
    for (std::size_t base = 1; base <= limit; ++base) {
        const double cells = static_cast<double>(base);
        if (whole(cells * input_delay_s) && whole(cells * state_delay_s)) return base;
    }
    return 0;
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

    // Grids 2^k N_0 (the last capped): N_0 = the smallest multiple >= 20 of the
    // aligned base when 2 N_0 fits under the cap, else min(40, cap)/2.
    const std::size_t cap = std::max<std::size_t>(options.max_grid, 8);
    const std::size_t first = std::min(kFirstGrid, cap);
    std::size_t coarse_grid = first / 2;
    std::size_t fine_grid = first;
    const std::size_t base = aligned_base(plant.input_delay_s, plant.state_delay_s, cap / 2);
    if (base > 0) {
        const std::size_t aligned = base * ((coarse_grid + base - 1) / base);
        if (2 * aligned <= cap) {
            coarse_grid = aligned;
            fine_grid = 2 * aligned;
        }
    }
    KernelSolution coarse = solve(plant, coarse_grid, options.solve);
    KernelSolution fine = solve(plant, fine_grid, options.solve);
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
