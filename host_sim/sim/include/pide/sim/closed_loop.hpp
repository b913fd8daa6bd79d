// pide/sim/closed_loop.hpp - the sampled loop: plant, zero-order hold, control law.
//
//     t_k = k T:  samples s_j = u(y_j, t_k), y_j = j/(M-1), j = 0..M-1 (s_{M-1} = outlet)
//                 U_k = law(s)                     held on [t_k, t_{k+1})
//     plant:      u(0, t) = U(t - D1_true),  u(1, t - D2_true) from its delay line
//
// When T is not a whole number of plant steps, the samples of t_k are taken at
// the plant step nearest to t_k, or at the step before it when the nearest
// lies after t_k + D1_true: U_k reaches the plant's inlet at t_k + D1_true and
// must be computed before then (a true D1 below half a plant step).
//
// The law is any callable; run() and run_generated() pass the firmware
// controller (already preloaded with the input and outlet histories) and its
// status, recorded per trace row. spec.noise is added to the outlet sample the
// law sees, then spec.faults rewrite the samples (sample_faults.hpp), never the
// plant. With M = 1 the law sees the outlet alone. With spec.reference, an
// explicit observer (reference_observer.hpp) takes the same outlet sample before
// the law runs, and every trace row carries its error ||u - uh||.
#pragma once

#include "pide/sim/plant.hpp"
#include "pide/sim/plant_model.hpp"
#include "pide/sim/reference_observer.hpp"
#include "pide/sim/run_types.hpp"
#include "pide/sim/sample_faults.hpp"
#include "pide/status.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace pide::sim {

using ControlLaw = std::function<double(std::span<const double> samples)>;
/// The law's report of the step it just took; an empty one reports nothing (status 0).
using StatusReader = std::function<pide::StepStatus()>;

class InputLine;
/// Called at every sample instant after U_k is held; returning false ends the run there.
using SampleObserver = std::function<bool(double t_s, const Plant& plant, const InputLine& input)>;

struct LoopSpec {
    PlantModel plant;  ///< with the TRUE delays
    std::size_t plant_grid = 400;
    double period_s = 0.01;
    std::size_t sensor_count = 101;  ///< 1: the outlet alone
    InitialState initial;            ///< complete (no empty function)
    double t_end_s = 12.0;
    std::size_t field_times = 300, field_points = 101;
    std::vector<SampleFault> faults;                 ///< on the samples the law sees
    OutletNoise noise;                               ///< on the outlet sample the law sees, before the faults
    std::optional<ReferenceObserverSpec> reference;  ///< the explicit observer beside the loop
};

/// Runs the loop from t = 0 to t_end; finite_time_s is left 0 for the caller.
/// Throws std::invalid_argument on a fault the loop cannot apply (FaultInjector).
RunResult simulate(const LoopSpec& spec, const ControlLaw& law, const SampleObserver& observer = {},
                   const StatusReader& status = {});

/// Advances the plant one step, t -> t + h, with the inlet u(0, t + h) = U(t + h - D1) of the held
/// input and the step of the hold in (t, t + h] that the plant tracks.
void step_plant(Plant& plant, const InputLine& input, double input_delay_s);

/// Reads the M sensor samples from the plant (linear interpolation off the nodes); M = 1: the outlet.
void read_sensors(const Plant& plant, std::span<double> samples);

}  // namespace pide::sim
