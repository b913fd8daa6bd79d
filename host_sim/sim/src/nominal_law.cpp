#include "pide/sim/nominal_law.hpp"

#include "pide/solver/solve.hpp"

#include <stdexcept>

namespace pide::sim {

NominalLaw::NominalLaw(const pide::solver::Plant& plant, std::size_t sensor_count, std::size_t min_solver_grid) {
    if (sensor_count < 2) throw std::invalid_argument("NominalLaw: needs at least 2 sensors");
    const std::size_t gaps = sensor_count - 1;
    const std::size_t per_gap = (min_solver_grid + gaps - 1) / gaps;
    const std::size_t grid = gaps * (per_gap < 1 ? 1 : per_gap);
    const std::vector<double> kn = pide::solver::nominal_gain(plant, grid);
    gains_.resize(sensor_count);
    coefficients_.resize(sensor_count);
    const double dy = 1.0 / static_cast<double>(gaps);
    for (std::size_t j = 0; j < sensor_count; ++j) {
        gains_[j] = kn[j * (grid / gaps)];
        const double weight = (j == 0 || j == gaps) ? 0.5 * dy : dy;
        coefficients_[j] = weight * gains_[j];
    }
}

double NominalLaw::operator()(std::span<const double> samples) const {
    if (samples.size() != coefficients_.size()) throw std::invalid_argument("NominalLaw: wrong sample count");
    double sum = 0.0;
    for (std::size_t j = 0; j < samples.size(); ++j) sum += coefficients_[j] * samples[j];
    return sum;
}

}  // namespace pide::sim
