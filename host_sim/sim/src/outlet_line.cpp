#include "pide/sim/outlet_line.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pide::sim {

OutletLine::OutletLine(double step_s, double window_s, std::function<double(double)> history)
    : step_s_(step_s), window_s_(window_s), history_(std::move(history)) {
    if (!(step_s > 0.0) || !(window_s >= 0.0)) throw std::invalid_argument("OutletLine: step must be > 0");
    ring_.assign(static_cast<std::size_t>(std::ceil(window_s / step_s)) + 3, 0.0);
    jumps_.assign(ring_.size(), 0.0);
}

void OutletLine::push(double value, double jump) {
    ring_[count_ % ring_.size()] = value;
    jumps_[count_ % ring_.size()] = jump;
    ++count_;
}

double OutletLine::jump_at(double t_s) const {
    if (t_s < 0.0) return 0.0;
    const double position = t_s / step_s_;
    const auto below = static_cast<std::size_t>(std::floor(position + 1e-9));
    if (position - static_cast<double>(below) > 1e-9) return 0.0;
    sample(below);  // the window check
    return jumps_[below % jumps_.size()];
}

double OutletLine::sample(std::size_t n) const {
    if (n >= count_ || count_ - n > ring_.size())
        throw std::logic_error("OutletLine: sample " + std::to_string(n) + " is outside the stored window");
    return ring_[n % ring_.size()];
}

double OutletLine::value_at(double t_s) const {
    if (t_s < 0.0) return history_scale_ * history_(t_s);
    const double position = t_s / step_s_;
    auto below = static_cast<std::size_t>(std::floor(position + 1e-9));
    const double weight = position - static_cast<double>(below);
    if (weight <= 1e-9) return sample(below);
    return (1.0 - weight) * sample(below) + weight * sample(below + 1);
}

void OutletLine::scale(double factor) {
    for (double& v : ring_) v *= factor;
    for (double& v : jumps_) v *= factor;
    history_scale_ *= factor;
}

double OutletLine::energy_over_window() const {
    const auto lags = static_cast<std::size_t>(std::floor(window_s_ / step_s_ + 1e-9));
    double sum = 0.0;
    for (std::size_t m = 0; m <= lags; ++m) {
        const double v = m < count_ ? sample(count_ - 1 - m)
                                    : history_scale_ * history_(-static_cast<double>(m + 1 - count_) * step_s_);
        sum += v * v;
    }
    return sum * step_s_;
}

}  // namespace pide::sim
