#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "kink_lines.hpp"
#include "pide/solver/solve.hpp"

namespace pide::solver {
namespace {

constexpr std::size_t kFirstGrid = 40;
constexpr std::size_t kSmallestGrid = 4;        // of solve()
constexpr std::size_t kSmallestHalvedGrid = 8;  // the smallest fixed grid whose N/2 is a grid
constexpr double kWholeSlack = 1e-9;            // relative, for N D whole

/// max |fine - coarse| over the three tables j1(y), g1(y), j0(s) as read by the
/// controller (interpolated), at the fine nodes and the fine cell midpoints
/// t = k/(2 N_fine): kinks between coarse nodes are seen.
double table_difference(const KernelSolution& fine, const KernelSolution& coarse) {
    const std::size_t points = 2 * fine.grid();
    double difference = 0.0;
    for (std::size_t k = 0; k <= points; ++k) {
        const double at = static_cast<double>(k) / static_cast<double>(points);
        difference = std::max({difference, std::abs(fine.j1(at) - coarse.j1(at)), std::abs(fine.j0(at) - coarse.j0(at)),
                               std::abs(fine.g1(at) - coarse.g1(at))});
    }
    return difference;
}

double scale_of(const KernelSolution& solution) { return solution.max_abs() > 0.0 ? solution.max_abs() : 1.0; }

/// Observed order p of grids N'' < N' < N with table differences d' (N'', N')
/// and d (N', N), both relative: for errors C N^-p,
///     d'/d = r^p (r'^p - 1) / (r^p - 1),   r' = N'/N'', r = N/N'
/// (r^p when r' = r), increasing in p; solved by bisection on [0, 8].
double observed_order(double ratio_below, double ratio, double quotient) {
    auto model = [&](double p) {
        return std::pow(ratio, p) * (std::pow(ratio_below, p) - 1.0) / (std::pow(ratio, p) - 1.0);
    };
    double lo = 1e-6;
    double hi = 8.0;
    if (!(quotient > model(lo))) return 0.0;
    if (quotient >= model(hi)) return hi;
    for (int step = 0; step < 60; ++step) {
        const double mid = 0.5 * (lo + hi);
        (model(mid) < quotient ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// Richardson estimate of the error of `fine` from its difference d to `coarse`:
///     e = d / ((N/N')^p - 1)
/// with p = 2, the scheme's order, unless the difference d' of the grid pair
/// below (`coarser`, `coarse`) shows slower convergence: an observed order
/// below kTrustedOrder replaces p (at least kLowestOrder), so a pre-asymptotic
/// pair cannot claim second-order accuracy.
struct Estimate {
    double error = std::numeric_limits<double>::infinity();
    double order = 0.0;       ///< observed; 0 without a third grid
    double used_order = 2.0;  ///< p of the estimate
};

constexpr double kTrustedOrder = 1.8;
constexpr double kLowestOrder = 0.5;
constexpr double kRoundoffDifference = 1e-12;  // relative: no order is observable below it

Estimate richardson_estimate(const KernelSolution& fine, const KernelSolution& coarse, const KernelSolution* coarser) {
    Estimate estimate;
    const double ratio = static_cast<double>(fine.grid()) / static_cast<double>(coarse.grid());
    if (ratio <= 1.0) return estimate;  // no coarser grid to compare with
    const double difference = table_difference(fine, coarse);
    double order = 2.0;
    if (coarser != nullptr && coarser->grid() < coarse.grid()) {
        const double below = table_difference(coarse, *coarser) / scale_of(coarse);
        const double below_ratio = static_cast<double>(coarse.grid()) / static_cast<double>(coarser->grid());
        estimate.order = observed_order(below_ratio, ratio, below * scale_of(fine) / difference);
        if (difference > kRoundoffDifference * scale_of(fine) && estimate.order < kTrustedOrder)
            order = std::max(estimate.order, kLowestOrder);
    }
    estimate.error = difference / (std::pow(ratio, order) - 1.0) / scale_of(fine);
    estimate.used_order = order;
    return estimate;
}

/// The error of the COARSEST of three grids N < N' < N'' (the fixed grids
/// below kSmallestHalvedGrid, which have no grid of at least 4 below them):
///     e_N = d / (1 - (N/N')^p),   d = max |T_N' - T_N|,
/// with p as richardson_estimate() finds it for the pair (N', N'') over N.
Estimate coarsest_estimate(const KernelSolution& coarsest, const KernelSolution& middle, const KernelSolution& finest) {
    Estimate estimate = richardson_estimate(finest, middle, &coarsest);
    const double ratio = static_cast<double>(middle.grid()) / static_cast<double>(coarsest.grid());
    estimate.error =
        table_difference(middle, coarsest) / (1.0 - std::pow(ratio, -estimate.used_order)) / scale_of(coarsest);
    return estimate;
}

/// A table piece between two kinks, or a kink and a table end, that spans
/// kNarrowLow .. kNarrowHigh cells has one node, near one of its ends, and is
/// interpolated by the chord through its end values (eno_interpolation.hpp).
/// The chord misses the curvature the Volterra term builds there (about
/// [J_y] f), an error of up to about 3 times the scheme's that does not change
/// with N while the piece is that narrow, so no Richardson pair sees it. The
/// automatic grid does not stop on such a grid; when the cap or a fixed grid
/// leaves one, the estimate is widened by kNarrowWidening.
constexpr double kNarrowLow = 0.4;   // [cells]
constexpr double kNarrowHigh = 1.5;  // [cells]
constexpr double kNarrowWidening = 4.0;

bool has_narrow_piece(std::size_t grid, const std::vector<double>& gaps) {
    const double cells = static_cast<double>(grid);
    return std::any_of(gaps.begin(), gaps.end(),
                       [cells](double gap) { return gap * cells >= kNarrowLow && gap * cells < kNarrowHigh; });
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

AutoSolve make_result(KernelSolution solution, Estimate estimate, const std::vector<double>& gaps, double tolerance,
                      double seconds) {
    if (has_narrow_piece(solution.grid(), gaps)) estimate.error *= kNarrowWidening;
    // The separable f's error, relative to max |f|, taken as the same relative error of the tables.
    estimate.error += solution.approximation_error();
    const std::size_t grid = solution.grid();
    const double max_abs = solution.max_abs();
    const std::size_t rank = solution.rank();
    // A non-finite estimate never counts as reached.
    const bool reached = estimate.error <= tolerance;
    return AutoSolve{std::move(solution), grid, estimate.error, max_abs, seconds, rank, reached, estimate.order};
}

}  // namespace

AutoSolve solve_auto(const Plant& plant, const AutoOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    const std::vector<double> gaps = detail::kink_gaps(plant.input_delay_s, plant.state_delay_s);
    SolveOptions tables_only = options.solve;
    tables_only.surfaces = false;
    if (options.grid) {
        const std::size_t grid = *options.grid;
        if (grid < kSmallestHalvedGrid) {
            // N/2 would be below the solver's smallest grid: compare with 2N and 4N instead.
            KernelSolution solution = solve(plant, grid, options.solve);
            const KernelSolution middle = solve(plant, 2 * grid, tables_only);
            const KernelSolution finest = solve(plant, 4 * grid, tables_only);
            const Estimate estimate = coarsest_estimate(solution, middle, finest);
            return make_result(std::move(solution), estimate, gaps, options.relative_tolerance, elapsed());
        }
        std::optional<KernelSolution> coarser;
        if (grid / 4 >= kSmallestGrid) coarser = solve(plant, grid / 4, tables_only);
        const KernelSolution coarse = solve(plant, grid / 2, tables_only);
        KernelSolution fine = solve(plant, grid, options.solve);
        const Estimate estimate = richardson_estimate(fine, coarse, coarser ? &*coarser : nullptr);
        return make_result(std::move(fine), estimate, gaps, options.relative_tolerance, elapsed());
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
    KernelSolution coarser = solve(plant, std::max(coarse_grid / 2, kSmallestGrid), tables_only);
    KernelSolution coarse = solve(plant, coarse_grid, tables_only);
    KernelSolution fine = solve(plant, fine_grid, options.solve);
    for (;;) {
        const Estimate estimate = richardson_estimate(fine, coarse, &coarser);
        // A non-finite kernel does not get better on a finer grid.
        const bool done = !(estimate.error > options.relative_tolerance) && !has_narrow_piece(fine.grid(), gaps);
        if (done || fine.grid() >= cap || !fine.all_finite()) break;
        const std::size_t next = std::min(2 * fine.grid(), cap);
        coarser = std::move(coarse);
        coarse = std::move(fine);
        fine = solve(plant, next, options.solve);
    }
    const Estimate estimate = richardson_estimate(fine, coarse, &coarser);
    return make_result(std::move(fine), estimate, gaps, options.relative_tolerance, elapsed());
}

}  // namespace pide::solver
