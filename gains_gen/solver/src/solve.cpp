#include "pide/solver/solve.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "marching.hpp"

namespace pide::solver {
namespace {

void check_arguments(const Plant& plant, std::size_t grid, bool needs_delays) {
    if (grid < 4) throw std::invalid_argument("pide::solver: grid must be at least 4, got " + std::to_string(grid));
    if (!needs_delays) return;
    auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
    if (!positive(plant.input_delay_s))
        throw std::invalid_argument("pide::solver: input delay D1 must be > 0, got " +
                                    std::to_string(plant.input_delay_s));
    if (!positive(plant.state_delay_s))
        throw std::invalid_argument("pide::solver: state delay D2 must be > 0, got " +
                                    std::to_string(plant.state_delay_s));
}

}  // namespace

KernelSolution solve(const Plant& plant, std::size_t grid, const SolveOptions& options) {
    check_arguments(plant, grid, true);
    detail::SampledPlant sampled = detail::sample_plant(plant, grid, options);
    detail::KMarch k = detail::march_k(sampled, detail::KInflow::delayed, plant.state_delay_s, options.surfaces);
    detail::JMarch j = detail::march_j(sampled, k, plant.input_delay_s, plant.state_delay_s, options.surfaces);
    return KernelSolution(MarchedKernels{.grid = grid,
                                         .input_delay_s = plant.input_delay_s,
                                         .state_delay_s = plant.state_delay_s,
                                         .rank = sampled.rank(),
                                         .approximation_error = sampled.approximation_error(),
                                         .k_table = std::move(k.k_table),
                                         .j_table = std::move(j.j_table),
                                         .f_boundary = std::move(k.f_boundary),
                                         .level_s = std::move(j.level_s),
                                         .j0_levels = std::move(j.j0_levels),
                                         .gamma_levels = std::move(j.gamma_levels)});
}

std::vector<double> nominal_gain(const Plant& plant, std::size_t grid, const SolveOptions& options) {
    check_arguments(plant, grid, false);
    const detail::SampledPlant sampled = detail::sample_plant(plant, grid, options);
    const detail::KMarch k = detail::march_k(sampled, detail::KInflow::nominal, 0.0);
    return std::vector<double>(k.k_table.begin(), k.k_table.begin() + static_cast<std::ptrdiff_t>(grid + 1));
}

}  // namespace pide::solver
