#include "pide/sim/input_line.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pide::sim {

InputLine::InputLine(double period_s, std::function<double(double)> history)
    : period_s_(period_s), history_(std::move(history)) {
    if (!(period_s > 0.0)) throw std::invalid_argument("InputLine: period must be > 0");
}

void InputLine::push(double value) { values_.push_back(value); }

double InputLine::value_at(double t_s) const {
    if (t_s < 0.0) return history_scale_ * history_(t_s);
    const auto k = static_cast<std::size_t>(std::floor(t_s / period_s_ + 1e-9));
    if (k >= values_.size())
        throw std::logic_error("InputLine: input at t = " + std::to_string(t_s) + " is not held yet");
    return values_[k];
}

void InputLine::scale(double factor) {
    for (double& v : values_) v *= factor;
    history_scale_ *= factor;
}

double InputLine::energy_over_window(double window_s) const {
    const auto periods = static_cast<std::size_t>(std::ceil(window_s / period_s_ - 1e-9));
    double sum = 0.0;
    for (std::size_t m = 0; m < periods && m < values_.size(); ++m) {
        const double v = values_[values_.size() - 1 - m];
        sum += v * v;
    }
    return sum * period_s_;
}

}  // namespace pide::sim
