#include "pide/sim/reference_observer.hpp"

#include "pide/sim/input_line.hpp"

#include <algorithm>
#include <cmath>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace pide::sim {

ReferenceObserver::ReferenceObserver(const ReferenceObserverSpec& spec, std::size_t grid, double period_s,
                                     std::function<double(double)> outlet_history)
    : spec_(spec), grid_(grid), measured_(std::make_shared<MeasuredOutlet>(period_s, std::move(outlet_history))) {
    if (!spec.gain) throw std::invalid_argument("ReferenceObserver: needs the injection gain p(x)");
    // The estimate's initial source needs y(0): it is built at the first sample.
}

void ReferenceObserver::update(double outlet_sample, const InputLine& input, double plant_time_s) {
    if (std::isfinite(outlet_sample)) last_finite_ = outlet_sample;
    // The jump of y at t_k: the step of U at t_k - 1 - D1 (at a sample instant when D1 is whole periods).
    const double period = measured_->period_s();
    const double left_inlet = static_cast<double>(measured_->count()) * period - 1.0 - spec_.model.input_delay_s;
    const std::optional<HoldStep> arriving = input.step_between(left_inlet - 0.5 * period, left_inlet + 0.5 * period);
    const bool on_sample = arriving && std::fabs(arriving->time_s - left_inlet) <= 1e-9 * period;
    measured_->push(last_finite_, on_sample ? arriving->jump : 0.0);
    if (!estimate_) {
        OutletInjection injection{spec_.gain, [measured = measured_](double t_s) { return measured->value_at(t_s); },
                                  [measured = measured_](double t_s) { return measured->mean_at(t_s); }};
        estimate_ = std::make_unique<Plant>(
            spec_.model, grid_, [](double) { return 0.0; }, std::move(injection));
    }
    Plant& uh = *estimate_;
    const double h = uh.step_s();
    const double d1 = spec_.model.input_delay_s;
    while (uh.time_s() < plant_time_s - 0.5 * h && input.known_at(uh.time_s() + h - d1)) {
        const InletStep in = input.inlet_step(uh.time_s() + h - d1, h);
        uh.step(in.value, in.jump, in.age);
    }
}

double ReferenceObserver::error_norm(const Plant& plant) const {
    const std::span<const double> u = plant.field();
    if (!estimate_) throw std::logic_error("ReferenceObserver: no sample taken yet");
    const std::span<const double> uh = estimate_->field();
    if (u.size() != uh.size()) throw std::invalid_argument("ReferenceObserver: the plant is on another grid");
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < u.size(); ++i) {
        const double a = u[i] - uh[i];
        const double b = u[i + 1] - uh[i + 1];
        sum += 0.5 * (a * a + b * b);
    }
    return std::sqrt(sum * estimate_->step_s());
}

}  // namespace pide::sim
