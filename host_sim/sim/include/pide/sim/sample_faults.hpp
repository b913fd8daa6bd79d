// pide/sim/sample_faults.hpp - sensor faults injected into what the controller sees.
//
// At sample instant t_k = k T the loop reads s_j = u(y_j, t_k) (j = M-1: the outlet),
// lets the faults rewrite a copy, and hands that copy to the law; the plant, the
// trace's u_outlet and the norms stay the true ones. A fault starts at the first
// sample instant at or after t_s (k0 = ceil(t_s / T), within 1e-9 periods) and
// lasts `steps` samples, k0 .. k0 + steps - 1:
//
//     nan     s_j = NaN                                     (a burst, or an outlet dropout)
//     stuck   s_j = value, or s_j at k0 if value is NaN     (a sensor that froze)
//     spike   s_j = value                                   (steps = 1: a single wrong reading)
//
// Faults apply in the order given; a later one overrides an earlier one on the
// same sample (a stuck sensor holds the reading the earlier faults left at k0).
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace pide::sim {

enum class SampleFaultKind { nan, stuck, spike };

struct SampleFault {
    SampleFaultKind kind = SampleFaultKind::nan;
    std::vector<std::size_t> sensors;                         ///< sample indices 0..M-1 (M-1: the outlet)
    double t_s = 0.0;                                         ///< starts at the first sample instant at or after t_s
    std::size_t steps = 1;                                    ///< samples affected; kUntilTheEnd: all from the start on
    double value = std::numeric_limits<double>::quiet_NaN();  ///< stuck (NaN: the reading at the start), spike

    static constexpr std::size_t kUntilTheEnd = std::numeric_limits<std::size_t>::max();
};

/// k0 of a fault starting at t_s: the first sample instant k T >= t_s (within 1e-9 periods).
std::size_t first_fault_sample(double t_s, double period_s);

/// The sample instants in [t_s, t_s + duration_s) (the same tolerance), 0 when none.
std::size_t samples_within(double t_s, double duration_s, double period_s);

class FaultInjector {
public:
    /// Throws std::invalid_argument, naming the fault by its position (1-based), on a sensor
    /// index >= sensor_count, no sensors, steps = 0, t_s < 0 or not finite, a spike value not finite.
    FaultInjector(std::vector<SampleFault> faults, double period_s, std::size_t sensor_count);

    /// Rewrites the samples of instant k (calls with k = 0, 1, 2, ...).
    void apply(std::size_t k, std::span<double> samples);
    bool empty() const { return faults_.empty(); }

private:
    struct Scheduled {
        SampleFault fault;
        std::size_t first = 0;
        std::vector<double> held;  ///< stuck: the readings held, per sensor of the fault
    };
    std::vector<Scheduled> faults_;
};

}  // namespace pide::sim
