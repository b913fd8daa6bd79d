#include "pide/sim/input_line.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pide::sim {

InputLine::InputLine(double period_s, std::function<double(double)> history)
    : period_s_(period_s), history_(std::move(history)) {
    if (!(period_s > 0.0)) throw std::invalid_argument("InputLine: period must be > 0");
}

void InputLine::push(double value) { values_.push_back(value); }

double InputLine::held(std::size_t k) const {
    if (k >= values_.size())
        throw std::logic_error("InputLine: input of period " + std::to_string(k) + " is not held yet");
    return values_[k];
}

std::optional<std::size_t> InputLine::step_index(double t_s) const {
    const double nearest = std::round(t_s / period_s_);
    if (!(nearest >= 0.0) || std::fabs(t_s / period_s_ - nearest) > kTieTolerance) return std::nullopt;
    return static_cast<std::size_t>(nearest);
}

double InputLine::value_at(double t_s) const {
    const std::optional<std::size_t> step = step_index(t_s);
    if (step) return *step < values_.size() ? values_[*step] : older_side(*step);
    if (t_s < 0.0) return history_scale_ * history_(t_s);
    return held(static_cast<std::size_t>(std::floor(t_s / period_s_)));
}

bool InputLine::known_at(double t_s) const {
    // Half the tie tolerance: value_at's own rounding of t_s / T never disagrees at the boundary.
    return t_s / period_s_ <= static_cast<double>(values_.size()) + 0.5 * kTieTolerance;
}

std::optional<HoldStep> InputLine::step_between(double from_s, double to_s) const {
    const double last = std::floor(to_s / period_s_ + kTieTolerance);
    if (!(last >= 0.0) || !(last > from_s / period_s_ + kTieTolerance)) return std::nullopt;
    const auto k = static_cast<std::size_t>(last);
    if (k >= values_.size()) return std::nullopt;
    return HoldStep{values_[k] - older_side(k), last * period_s_};
}

InletStep InputLine::inlet_step(double to_s, double step_s) const {
    InletStep in;
    in.value = value_at(to_s);
    const std::optional<HoldStep> held_step = step_between(to_s - step_s, to_s);
    if (!held_step) return in;
    in.jump = held_step->jump;
    // A tie is the node itself: rounding of to_s must not move the jump off it (the plant
    // keeps a jump that sits exactly on its outlet node as a jump of the delayed outlet).
    const double since_s = to_s - held_step->time_s;
    in.age = since_s <= kTieTolerance * period_s_ ? 0.0 : std::min(since_s / step_s, 1.0 - 1e-12);
    return in;
}

double InputLine::older_side(std::size_t k) const { return k == 0 ? history_scale_ * history_(-0.0) : held(k - 1); }

void InputLine::scale(double factor) {
    for (double& v : values_) v *= factor;
    history_scale_ *= factor;
}

double InputLine::energy_over_window(double window_s) const {
    const auto periods = static_cast<std::size_t>(std::ceil(window_s / period_s_ - 1e-9));
    double sum = 0.0;
    for (std::size_t m = 0; m < periods; ++m) {
        const double v = m < values_.size()
                             ? values_[values_.size() - 1 - m]
                             : history_scale_ * history_(-static_cast<double>(m + 1 - values_.size()) * period_s_);
        sum += v * v;
    }
    return sum * period_s_;
}

}  // namespace pide::sim
