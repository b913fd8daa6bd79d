#include "pide/sim/closed_loop.hpp"

#include "pide/sim/input_line.hpp"
#include "pide/sim/plant_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace pide::sim {

void step_plant(Plant& plant, const InputLine& input, double input_delay_s) {
    const double h = plant.step_s();
    const InletStep in = input.inlet_step(plant.time_s() + h - input_delay_s, h);
    plant.step(in.value, in.jump, in.age);
}

void read_sensors(const Plant& plant, std::span<double> samples) {
    const std::size_t count = samples.size();
    if (count == 1) {
        samples[0] = plant.outlet();
        return;
    }
    for (std::size_t j = 0; j < count; ++j)
        samples[j] = plant.value_at(static_cast<double>(j) / static_cast<double>(count - 1));
}

namespace {

class FieldRecorder {
public:
    FieldRecorder(double t_end_s, std::size_t times, std::size_t points, double step_s)
        : t_end_s_(t_end_s), times_(times), half_step_s_(0.5 * step_s) {
        field_.x.resize(points);
        for (std::size_t q = 0; q < points; ++q)
            field_.x[q] = points > 1 ? static_cast<double>(q) / static_cast<double>(points - 1) : 0.0;
    }

    void offer(const Plant& plant) {
        while (next_ < times_ && next_time() <= plant.time_s() + half_step_s_) {
            field_.t_s.push_back(plant.time_s());
            for (double x : field_.x) field_.u.push_back(plant.value_at(x));
            ++next_;
        }
    }

    /// At the end of the run: times up to a step and a half ahead (the plant stopped a step
    /// short of the nearest step to t_end, see simulate()) from the last state.
    void finish(const Plant& plant) {
        while (next_ < times_ && next_time() <= plant.time_s() + 3.0 * half_step_s_) {
            field_.t_s.push_back(plant.time_s());
            for (double x : field_.x) field_.u.push_back(plant.value_at(x));
            ++next_;
        }
    }

    Field take() { return std::move(field_); }

private:
    double next_time() const {
        return times_ > 1 ? t_end_s_ * static_cast<double>(next_) / static_cast<double>(times_ - 1) : 0.0;
    }

    double t_end_s_;
    std::size_t times_;
    double half_step_s_;
    std::size_t next_ = 0;
    Field field_;
};

}  // namespace

RunResult simulate(const LoopSpec& spec, const ControlLaw& law, const SampleObserver& observer,
                   const StatusReader& status) {
    if (spec.sensor_count < 1) throw std::invalid_argument("simulate: needs at least 1 sensor");
    if (!(spec.period_s > 0.0) || !(spec.t_end_s >= 0.0))
        throw std::invalid_argument("simulate: period must be > 0 and t_end >= 0");
    Plant plant(spec.plant, spec.plant_grid, spec.initial.u0, spec.initial.outlet_history);
    InputLine input(spec.period_s, spec.initial.input_history);
    const double h = plant.step_s();
    if (spec.period_s < h * (1.0 - 1e-9))
        throw std::invalid_argument("simulate: the period is shorter than the plant step; use a finer plant grid");

    FaultInjector faults(spec.faults, spec.period_s, spec.sensor_count);
    GaussianNoise noise(spec.noise);
    std::optional<ReferenceObserver> reference;
    if (spec.reference) reference.emplace(*spec.reference, spec.plant_grid, spec.period_s, spec.initial.outlet_history);

    RunResult result;
    result.plant_grid = spec.plant_grid;
    result.period_on_grid = period_on_grid(spec.period_s, spec.plant_grid);
    result.has_observer_error = reference.has_value();
    FieldRecorder recorder(spec.t_end_s, spec.field_times, spec.field_points, h);
    recorder.offer(plant);
    std::vector<double> samples(spec.sensor_count);
    const auto sample_count = static_cast<std::size_t>(std::floor(spec.t_end_s / spec.period_s + 1e-9)) + 1;
    result.trace.reserve(sample_count);
    const double d1 = spec.plant.input_delay_s;
    // The step into t + h reads the inlet at t + h - D1: known unless it needs an input not computed yet.
    const auto inlet_known = [&] { return input.known_at(plant.time_s() + h - d1); };
    const auto advance = [&] {
        step_plant(plant, input, d1);
        recorder.offer(plant);
    };
    for (std::size_t k = 0; k < sample_count; ++k) {
        const double t_k = static_cast<double>(k) * spec.period_s;
        // Step to the plant time nearest to t_k (exactly t_k when T is on the grid), but not to one
        // whose inlet needs U_k, computed from these samples: off the grid, with D1 below half a step,
        // the nearest step can lie after t_k + D1, and the samples are then taken a step earlier.
        while (plant.time_s() < t_k - 0.5 * h && inlet_known()) advance();
        read_sensors(plant, samples);
        samples.back() = noise.add_to(samples.back());
        faults.apply(k, samples);
        if (reference) reference->update(samples.back(), input, plant.time_s());
        const double applied = law(samples);
        const pide::StepStatus step_status = status ? status() : pide::StepStatus{};
        input.push(applied);
        const double norm = plant.l2_norm();
        result.trace.push_back({t_k, norm, applied, plant.outlet(), step_status.flags, step_status.bad_samples,
                                reference ? reference->error_norm(plant) : std::numeric_limits<double>::quiet_NaN()});
        result.peak_norm = std::max(result.peak_norm, norm);
        if (observer && !observer(t_k, plant, input)) {
            result.field = recorder.take();
            return result;
        }
    }
    while (plant.time_s() < spec.t_end_s - 0.5 * h && inlet_known()) advance();
    recorder.finish(plant);
    result.field = recorder.take();
    return result;
}

}  // namespace pide::sim
