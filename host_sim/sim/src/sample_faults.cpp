#include "pide/sim/sample_faults.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "pide/sim/input_line.hpp"

namespace pide::sim {

namespace {

/// ceil(x) for x a time in periods, with the input line's tie tolerance.
double ceil_periods(double periods) { return std::ceil(periods - InputLine::kTieTolerance); }

}  // namespace

std::size_t first_fault_sample(double t_s, double period_s) {
    return static_cast<std::size_t>(std::max(0.0, ceil_periods(t_s / period_s)));
}

std::size_t samples_within(double t_s, double duration_s, double period_s) {
    const std::size_t first = first_fault_sample(t_s, period_s);
    const std::size_t end = first_fault_sample(t_s + duration_s, period_s);
    return end > first ? end - first : 0;
}

FaultInjector::FaultInjector(std::vector<SampleFault> faults, double period_s, std::size_t sensor_count) {
    if (!(period_s > 0.0)) throw std::invalid_argument("FaultInjector: period must be > 0");
    for (std::size_t n = 0; n < faults.size(); ++n) {
        SampleFault& fault = faults[n];
        const std::string which = "fault " + std::to_string(n + 1) + ": ";
        if (fault.sensors.empty()) throw std::invalid_argument(which + "no sensors");
        for (std::size_t j : fault.sensors)
            if (j >= sensor_count)
                throw std::invalid_argument(which + "sensor " + std::to_string(j) + " is not one of the " +
                                            std::to_string(sensor_count) + " samples");
        if (fault.steps == 0) throw std::invalid_argument(which + "lasts no sample");
        if (!(fault.t_s >= 0.0) || !std::isfinite(fault.t_s)) throw std::invalid_argument(which + "t must be >= 0");
        if (fault.kind == SampleFaultKind::spike && !std::isfinite(fault.value))
            throw std::invalid_argument(which + "a spike needs a finite value");
        const std::size_t first = first_fault_sample(fault.t_s, period_s);
        faults_.push_back({std::move(fault), first, {}});
    }
}

void FaultInjector::apply(std::size_t k, std::span<double> samples) {
    for (Scheduled& s : faults_) {
        const SampleFault& f = s.fault;
        if (k < s.first || k - s.first >= f.steps) continue;
        if (f.kind == SampleFaultKind::stuck && s.held.empty()) {
            for (std::size_t j : f.sensors) s.held.push_back(std::isnan(f.value) ? samples[j] : f.value);
        }
        for (std::size_t i = 0; i < f.sensors.size(); ++i) {
            double& sample = samples[f.sensors[i]];
            switch (f.kind) {
            case SampleFaultKind::nan: sample = std::numeric_limits<double>::quiet_NaN(); break;
            case SampleFaultKind::stuck: sample = s.held[i]; break;
            case SampleFaultKind::spike: sample = f.value; break;
            }
        }
    }
}

}  // namespace pide::sim
