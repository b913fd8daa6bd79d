#include "pide/sim/measured_outlet.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pide::sim {

namespace {
constexpr double kOnSample = 1e-9;  // periods: a time this close to k T is the sample instant
}

MeasuredOutlet::MeasuredOutlet(double period_s, std::function<double(double)> history)
    : period_s_(period_s), history_(std::move(history)) {
    if (!(period_s > 0.0) || !history_) throw std::invalid_argument("MeasuredOutlet: needs a period > 0 and a history");
}

void MeasuredOutlet::push(double value, double jump) {
    values_.push_back(value);
    jumps_.push_back(jump);
}

double MeasuredOutlet::value_at(double t_s) const { return read(t_s, false); }
double MeasuredOutlet::mean_at(double t_s) const { return read(t_s, true); }

double MeasuredOutlet::read(double t_s, bool mean) const {
    const double position = t_s / period_s_;
    if (position < -kOnSample) return history_(t_s);
    const double newest = static_cast<double>(values_.size()) - 1.0;
    if (values_.empty() || position > newest + 1.0)
        throw std::logic_error("MeasuredOutlet: y(" + std::to_string(t_s) + ") is not measured yet");
    const double nearest = std::round(position);
    if (std::fabs(position - nearest) <= kOnSample || position >= newest) {
        const auto k = static_cast<std::size_t>(std::fmin(std::fmax(nearest, 0.0), newest));
        return mean ? values_[k] - 0.5 * jumps_[k] : values_[k];
    }
    const auto below = static_cast<std::size_t>(std::floor(position));
    const double w = position - static_cast<double>(below);
    return (1.0 - w) * values_[below] + w * (values_[below + 1] - jumps_[below + 1]);
}

}  // namespace pide::sim
