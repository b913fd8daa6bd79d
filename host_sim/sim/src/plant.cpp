#include "pide/sim/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include "pide/dot_product.hpp"
#include "pide/finite.hpp"
#include "pide/sim/plant_grid.hpp"

namespace pide::sim {

// The dense rows use the controller's eight-lane dot product (pide/dot_product.hpp),
// which pipelines and vectorises without reassociation by the compiler.
using pide::dot;

Plant::Plant(const PlantModel& model, std::size_t grid, const std::function<double(double)>& initial_field,
             std::function<double(double)> outlet_history, KernelPath path)
    : grid_(grid),
      step_s_(1.0 / static_cast<double>(grid)),
      state_delay_s_(model.state_delay_s),
      outlet_line_(1.0 / static_cast<double>(grid), model.state_delay_s, std::move(outlet_history)) {
    if (grid < 2 || grid > kMaxPlantGrid)
        throw std::invalid_argument("plant grid must be between 2 and " + std::to_string(kMaxPlantGrid) + ", got " +
                                    std::to_string(grid));
    if (!(model.input_delay_s > 0.0) || !(model.state_delay_s >= step_s_))
        throw std::invalid_argument("plant delays must satisfy D1 > 0 and D2 >= plant step 1/" + std::to_string(grid) +
                                    " (D1 = " + std::to_string(model.input_delay_s) +
                                    ", D2 = " + std::to_string(model.state_delay_s) + ")");
    const std::size_t n = grid + 1;
    u_.resize(n);
    c_.resize(n);
    f_diagonal_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double x = static_cast<double>(i) * step_s_;
        u_[i] = initial_field(x);
        c_[i] = model.c(x);
        if (!std::isfinite(u_[i]) || !std::isfinite(c_[i]))
            throw std::invalid_argument("initial field or c is not finite at x = " + std::to_string(x));
    }
    if (path != KernelPath::dense) {
        if (auto factors = factor_kernel(model.f, grid)) {
            factors_ = std::move(*factors);
            low_rank_ = true;
        } else if (path == KernelPath::low_rank) {
            throw std::invalid_argument("plant kernel f is not numerically low-rank at 1e-12");
        }
    }
    if (low_rank_) {
        for (std::size_t i = 0; i < n; ++i) {
            f_diagonal_[i] = model.f(static_cast<double>(i) * step_s_, static_cast<double>(i) * step_s_);
            if (!std::isfinite(f_diagonal_[i]))
                throw std::invalid_argument("plant kernel f is not finite at x = y = " +
                                            std::to_string(static_cast<double>(i) * step_s_));
        }
    } else {
        if (grid > kMaxDensePlantGrid)
            throw std::invalid_argument("plant kernel f is not low-rank, and its triangle at plant grid " +
                                        std::to_string(grid) + " is above the largest dense grid, " +
                                        std::to_string(kMaxDensePlantGrid));
        f_dense_ = sample_kernel_triangle(model.f, grid);
        for (std::size_t i = 0; i < n; ++i) f_diagonal_[i] = f_dense_.row(i)[0];
    }
    implicit_scale_.resize(n);
    for (std::size_t i = 0; i < n; ++i) implicit_scale_[i] = 1.0 / (1.0 - 0.25 * step_s_ * step_s_ * f_diagonal_[i]);
    suffix_.assign(factors_.rank, 0.0);
    if (low_rank_ && factors_.rank == 1) {
        known_part_.assign(n, 0.0);
        drive_.assign(n, 0.0);
        chain_.assign(n, 0.0);
        growth_.resize(n);
        coupling_.resize(n);
        const double h2 = step_s_ * step_s_;
        for (std::size_t i = 0; i < n; ++i) {
            coupling_[i] = 2.0 * h2 * factors_.a[i] / (4.0 - h2 * f_diagonal_[i]);
            growth_[i] = 1.0 + coupling_[i] * factors_.b[i];
        }
    }
    u_next_.resize(n);
    mean_next_.resize(n);
    jump_.assign(n, 0.0);
    jump_next_.assign(n, 0.0);
    offset_.assign(n, 0.0);
    offset_next_.assign(n, 0.0);
    source_.resize(n);
    source_next_.resize(n);
    outlet_line_.push(u_[grid_]);
    initial_source();
}

Plant::Plant(const PlantModel& model, std::size_t grid, const std::function<double(double)>& initial_field,
             OutletInjection injection, KernelPath path)
    : Plant(model, grid, initial_field, injection.measurement, path) {
    if (!injection.gain || !injection.measurement)
        throw std::invalid_argument("Plant: an outlet injection needs a gain and a measurement");
    delayed_measurement_ =
        injection.delayed_measurement ? std::move(injection.delayed_measurement) : injection.measurement;
    measurement_ = std::move(injection.measurement);
    injection_.resize(grid_ + 1);
    for (std::size_t i = 0; i <= grid_; ++i) {
        injection_[i] = injection.gain(static_cast<double>(i) * step_s_);
        if (!std::isfinite(injection_[i]))
            throw std::invalid_argument("Plant: the injection gain is not finite at x = " +
                                        std::to_string(static_cast<double>(i) * step_s_));
    }
    known_.assign(grid_ + 1, 0.0);
    initial_source();
}

double Plant::delayed_outlet(double t_s) const {
    return measurement_ ? delayed_measurement_(t_s - state_delay_s_) : outlet_line_.value_at(t_s - state_delay_s_);
}

void Plant::initial_source() {
    const std::size_t n = grid_ + 1;
    const double delayed = delayed_outlet(0.0);
    const double innovation = measurement_ ? measurement_(0.0) - u_[grid_] : 0.0;
    const auto known = [&](std::size_t i) {
        return c_[i] * delayed + (measurement_ ? injection_[i] * innovation : 0.0);
    };
    source_[grid_] = known(grid_);
    const std::size_t rank = low_rank_ ? factors_.rank : 0;
    std::vector<double> suffix(rank);
    for (std::size_t r = 0; r < rank; ++r) suffix[r] = 0.5 * factors_.b[r * n + grid_] * u_[grid_];
    for (std::size_t i = grid_; i-- > 0;) {
        double rest = 0.0;
        if (low_rank_) {
            for (std::size_t r = 0; r < rank; ++r) rest += factors_.a[r * n + i] * suffix[r];
            for (std::size_t r = 0; r < rank; ++r) suffix[r] += factors_.b[r * n + i] * u_[i];
        } else {
            const double* row = f_dense_.row(i);
            rest = 0.5 * row[grid_ - i] * u_[grid_] + dot(row + 1, &u_[i + 1], grid_ - i - 1);
        }
        source_[i] = known(i) + step_s_ * (0.5 * f_diagonal_[i] * u_[i] + rest);
    }
}

void Plant::step(double inlet_value, double inlet_jump, double jump_age) {
    const std::size_t last = grid_;
    if (!(jump_age >= 0.0 && jump_age < 1.0)) throw std::invalid_argument("Plant::step: jump_age must be in [0, 1)");
    // The trapezoid in time reads the delayed outlet on the step's side of a jump that sits
    // exactly on a step boundary: the older side at the end, the newer side at the start
    // (S^n, computed a step ago on its older side, moves by c times the jump).
    const double t_next_s = static_cast<double>(steps_ + 1) * step_s_;
    const double end_jump = measurement_ ? 0.0 : outlet_line_.jump_at(t_next_s - state_delay_s_);
    const double delayed = delayed_outlet(t_next_s) - 0.5 * end_jump;
    if (start_jump_ != 0.0)
        for (std::size_t i = 0; i <= last; ++i) source_[i] += c_[i] * start_jump_;
    start_jump_ = end_jump;
    jump_next_[0] = inlet_jump;
    offset_next_[0] = (jump_age - 0.5) * inlet_jump;
    std::copy(jump_.begin(), jump_.end() - 1, jump_next_.begin() + 1);
    std::copy(offset_.begin(), offset_.end() - 1, offset_next_.begin() + 1);
    // Node N: the integral over [1, 1] vanishes.
    const double* c = c_.data();
    double scale = delayed;
    if (measurement_) {
        // Observer mode: the injection at node N is implicit; then the known part per node.
        const double y = measurement_(static_cast<double>(steps_ + 1) * step_s_);
        const double h = step_s_;
        u_next_[last] = (u_[last - 1] + 0.5 * h * (source_[last - 1] + c_[last] * delayed + injection_[last] * y)) /
                        (1.0 + 0.5 * h * injection_[last]);
        const double innovation = y - u_next_[last];
        for (std::size_t i = 0; i <= last; ++i) known_[i] = c_[i] * delayed + injection_[i] * innovation;
        c = known_.data();
        scale = 1.0;
    } else {
        u_next_[last] = u_[last - 1] + 0.5 * step_s_ * (source_[last - 1] + c_[last] * delayed);
    }
    source_next_[last] = c[last] * scale;
    if (low_rank_ && factors_.rank == 1) {
        sweep_rank_one(inlet_value, c, scale);
    } else if (low_rank_) {
        sweep_low_rank(inlet_value, c, scale);
    } else {
        sweep_dense(inlet_value, c, scale);
    }
    u_.swap(u_next_);
    source_.swap(source_next_);
    jump_.swap(jump_next_);
    offset_.swap(offset_next_);
    ++steps_;
    outlet_line_.push(u_[last] + offset_[last], offset_[last] == -0.5 * jump_[last] ? jump_[last] : 0.0);
}

// Node i < N given rest = sum_{i<j<N} f_ij m_j + f_iN u_N / 2 at n+1: value and source; returns m_i.
inline double Plant::update_node(std::size_t i, double rest, const double* c, double delayed, double inlet_value) {
    const double h = step_s_;
    const double offset = offset_next_[i];
    const double value =
        i == 0 ? inlet_value
               : (u_[i - 1] + 0.5 * h * (source_[i - 1] + c[i] * delayed + h * f_diagonal_[i] * offset + h * rest)) *
                     implicit_scale_[i];
    u_next_[i] = value;
    source_next_[i] = c[i] * delayed + h * (0.5 * f_diagonal_[i] * (value + 2.0 * offset) + rest);
    return value + offset;
}

void Plant::sweep_dense(double inlet_value, const double* c, double delayed) {
    const double half_outlet = 0.5 * u_next_[grid_];
    for (std::size_t i = grid_; i-- > 0;) {
        const double* row = f_dense_.row(i);
        const double rest = row[grid_ - i] * half_outlet + dot(row + 1, &mean_next_[i + 1], grid_ - i - 1);
        mean_next_[i] = update_node(i, rest, c, delayed, inlet_value);
    }
}

void Plant::sweep_low_rank(double inlet_value, const double* c, double delayed) {
    const std::size_t n = grid_ + 1;
    const std::size_t rank = factors_.rank;
    const double* a = factors_.a.data();
    const double* b = factors_.b.data();
    double* suffix = suffix_.data();
    for (std::size_t r = 0; r < rank; ++r) suffix[r] = 0.5 * b[r * n + grid_] * u_next_[grid_];
    for (std::size_t i = grid_; i-- > 0;) {
        double rest = 0.0;
        for (std::size_t r = 0; r < rank; ++r) rest += a[r * n + i] * suffix[r];
        const double mean = update_node(i, rest, c, delayed, inlet_value);
        for (std::size_t r = 0; r < rank; ++r) suffix[r] += b[r * n + i] * mean;
    }
}

// P_i and the drive H_i = b_i (P_i + o_i) first, then the chain S(i-1) = G_i S(i) + H_i
// four nodes at a time (S(i-4) = g4 S(i) + d4, the products and partial drives off the
// dependency chain), then the values and sources from it.
void Plant::sweep_rank_one(double inlet_value, const double* c, double delayed) {
    const std::size_t last = grid_;
    const double h = step_s_;
    const double* a = factors_.a.data();
    const double* b = factors_.b.data();
    const double* offset = offset_next_.data();
    const double* growth = growth_.data();
    const double* coupling = coupling_.data();
    const double* u = u_.data();
    const double* source = source_.data();
    const double* f_diagonal = f_diagonal_.data();
    const double* implicit_scale = implicit_scale_.data();
    double* known = known_part_.data();
    double* drive = drive_.data();
    double* chain = chain_.data();
    PIDE_LOOP_INDEPENDENT
    for (std::size_t i = 1; i < last; ++i) {
        const double p =
            (u[i - 1] + 0.5 * h * (source[i - 1] + c[i] * delayed + h * f_diagonal[i] * offset[i])) * implicit_scale[i];
        known[i] = p;
        drive[i] = b[i] * (p + offset[i]);
    }
    double suffix = 0.5 * b[last] * u_next_[last];
    std::size_t i = last - 1;
    for (; i >= 4; i -= 4) {
        const double g1 = growth[i], g2 = g1 * growth[i - 1], g3 = g2 * growth[i - 2], g4 = g3 * growth[i - 3];
        const double d1 = drive[i];
        const double d2 = growth[i - 1] * d1 + drive[i - 1];
        const double d3 = growth[i - 2] * d2 + drive[i - 2];
        const double d4 = growth[i - 3] * d3 + drive[i - 3];
        chain[i] = suffix;
        chain[i - 1] = g1 * suffix + d1;
        chain[i - 2] = g2 * suffix + d2;
        chain[i - 3] = g3 * suffix + d3;
        suffix = g4 * suffix + d4;
    }
    for (; i > 0; --i) {
        chain[i] = suffix;
        suffix = growth[i] * suffix + drive[i];
    }
    chain[0] = suffix;
    double* u_next = u_next_.data();
    double* source_next = source_next_.data();
    PIDE_LOOP_INDEPENDENT
    for (std::size_t k = 1; k < last; ++k) {
        const double value = known[k] + coupling[k] * chain[k];
        u_next[k] = value;
        source_next[k] = c[k] * delayed + h * (0.5 * f_diagonal[k] * (value + 2.0 * offset[k]) + a[k] * chain[k]);
    }
    u_next[0] = inlet_value;
    source_next[0] = c[0] * delayed + h * (0.5 * f_diagonal[0] * (inlet_value + 2.0 * offset[0]) + a[0] * chain[0]);
}

double Plant::value_at(double x) const {
    if (x <= 0.0) return u_.front();
    if (x >= 1.0) return u_.back();
    const double position = x * static_cast<double>(grid_);
    auto below = static_cast<std::size_t>(std::floor(position + 1e-9));
    const double weight = position - static_cast<double>(below);
    if (weight <= 1e-9 || below >= grid_) return u_[std::min(below, grid_)];
    return (1.0 - weight) * u_[below] + weight * u_[below + 1];
}

// Interval [x_i, x_{i+1}]: (h/2) (u_i^2 + u_{i+1}^2) + h o_i (2 u_i - J_i), exact for steps.
double Plant::l2_norm() const {
    double sum = 0.0;
    for (std::size_t i = 0; i < grid_; ++i)
        sum += 0.5 * (u_[i] * u_[i] + u_[i + 1] * u_[i + 1]) + offset_[i] * (2.0 * u_[i] - jump_[i]);
    return std::sqrt(std::fmax(0.0, sum * step_s_));
}

double Plant::state_energy() const {
    const double norm = l2_norm();
    return norm * norm + outlet_line_.energy_over_window();
}

void Plant::scale(double factor) {
    for (double& v : u_) v *= factor;
    for (double& v : source_) v *= factor;
    for (double& v : jump_) v *= factor;
    for (double& v : offset_) v *= factor;
    start_jump_ *= factor;
    outlet_line_.scale(factor);
}

}  // namespace pide::sim
