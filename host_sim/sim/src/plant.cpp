#include "pide/sim/plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include "pide/dot_product.hpp"

namespace pide::sim {

Plant::Plant(const PlantModel& model, std::size_t grid, const std::function<double(double)>& initial_field,
             std::function<double(double)> outlet_history, KernelPath path)
    : grid_(grid),
      step_s_(1.0 / static_cast<double>(grid)),
      state_delay_s_(model.state_delay_s),
      outlet_line_(1.0 / static_cast<double>(grid), model.state_delay_s, std::move(outlet_history)) {
    if (grid < 2) throw std::invalid_argument("plant grid must be >= 2, got " + std::to_string(grid));
    if (!(model.input_delay_s > 0.0) || !(model.state_delay_s >= step_s_))
        throw std::invalid_argument("plant delays must satisfy D1 > 0 and D2 >= plant step 1/" +
                                    std::to_string(grid) + " (D1 = " + std::to_string(model.input_delay_s) +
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
    std::vector<double> samples = sample_kernel(model.f, grid);
    for (std::size_t i = 0; i < n; ++i) f_diagonal_[i] = samples[i * n + i];
    if (path != KernelPath::dense) {
        if (auto factors = factor_kernel(samples, grid)) {
            factors_ = std::move(*factors);
            low_rank_ = true;
        } else if (path == KernelPath::low_rank) {
            throw std::invalid_argument("plant kernel f is not numerically low-rank at 1e-12");
        }
    }
    if (!low_rank_) f_dense_ = std::move(samples);
    implicit_scale_.resize(n);
    for (std::size_t i = 0; i < n; ++i) implicit_scale_[i] = 1.0 / (1.0 - 0.25 * step_s_ * step_s_ * f_diagonal_[i]);
    suffix_.assign(factors_.rank, 0.0);
    u_next_.resize(n);
    source_.resize(n);
    source_next_.resize(n);
    outlet_line_.push(u_[grid_]);
    initial_source();
}

double Plant::delayed_outlet(double t_s) const { return outlet_line_.value_at(t_s - state_delay_s_); }

void Plant::initial_source() {
    const std::size_t n = grid_ + 1;
    const double delayed = delayed_outlet(0.0);
    for (std::size_t i = 0; i < n; ++i) {
        double sum = 0.5 * f_diagonal_[i] * u_[i];
        for (std::size_t j = i + 1; j < n; ++j) {
            double fij = 0.0;
            if (low_rank_) {
                for (std::size_t r = 0; r < factors_.rank; ++r) fij += factors_.a[r * n + i] * factors_.b[r * n + j];
            } else {
                fij = f_dense_[i * n + j];
            }
            sum += (j == grid_ ? 0.5 : 1.0) * fij * u_[j];
        }
        source_[i] = c_[i] * delayed + (i == grid_ ? 0.0 : step_s_ * sum);
    }
}

void Plant::step(double inlet_value) {
    const std::size_t last = grid_;
    const double delayed = delayed_outlet(static_cast<double>(steps_ + 1) * step_s_);
    // Node N: the integral over [1, 1] vanishes.
    u_next_[last] = u_[last - 1] + 0.5 * step_s_ * (source_[last - 1] + c_[last] * delayed);
    source_next_[last] = c_[last] * delayed;
    if (low_rank_) {
        sweep_low_rank(inlet_value, delayed);
    } else {
        sweep_dense(inlet_value, delayed);
    }
    u_.swap(u_next_);
    source_.swap(source_next_);
    ++steps_;
    outlet_line_.push(u_[last]);
}

// Node i < N given rest = sum_{j > i} w_j f_ij u_j^{n+1} (w_N = 1/2): value and source.
inline double Plant::update_node(std::size_t i, double rest, double delayed, double inlet_value) {
    const double h = step_s_;
    const double value =
        i == 0 ? inlet_value
               : (u_[i - 1] + 0.5 * h * (source_[i - 1] + c_[i] * delayed + h * rest)) * implicit_scale_[i];
    u_next_[i] = value;
    source_next_[i] = c_[i] * delayed + h * (0.5 * f_diagonal_[i] * value + rest);
    return value;
}

// The dense rows use the controller's eight-lane dot product (pide/dot_product.hpp),
// which pipelines and vectorises without reassociation by the compiler.
using pide::dot;

void Plant::sweep_dense(double inlet_value, double delayed) {
    const std::size_t n = grid_ + 1;
    const double half_outlet = 0.5 * u_next_[grid_];
    for (std::size_t i = grid_; i-- > 0;) {
        const double* row = &f_dense_[i * n];
        const double rest = row[grid_] * half_outlet + dot(row + i + 1, &u_next_[i + 1], grid_ - i - 1);
        update_node(i, rest, delayed, inlet_value);
    }
}

void Plant::sweep_low_rank(double inlet_value, double delayed) {
    const std::size_t n = grid_ + 1;
    const std::size_t rank = factors_.rank;
    const double* a = factors_.a.data();
    const double* b = factors_.b.data();
    double* suffix = suffix_.data();
    for (std::size_t r = 0; r < rank; ++r) suffix[r] = 0.5 * b[r * n + grid_] * u_next_[grid_];
    for (std::size_t i = grid_; i-- > 0;) {
        double rest = 0.0;
        for (std::size_t r = 0; r < rank; ++r) rest += a[r * n + i] * suffix[r];
        const double value = update_node(i, rest, delayed, inlet_value);
        for (std::size_t r = 0; r < rank; ++r) suffix[r] += b[r * n + i] * value;
    }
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

double Plant::l2_norm() const {
    double sum = 0.5 * (u_.front() * u_.front() + u_.back() * u_.back());
    for (std::size_t i = 1; i < grid_; ++i) sum += u_[i] * u_[i];
    return std::sqrt(sum * step_s_);
}

double Plant::state_energy() const {
    const double norm = l2_norm();
    return norm * norm + outlet_line_.energy_over_window();
}

void Plant::scale(double factor) {
    for (double& v : u_) v *= factor;
    for (double& v : source_) v *= factor;
    outlet_line_.scale(factor);
}

}  // namespace pide::sim
