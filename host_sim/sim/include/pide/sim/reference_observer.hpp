// pide/sim/reference_observer.hpp - an explicit outlet observer run beside the loop: the
// independent reference for the estimate that the outlet controller folds into its filters.
//
//     uh_t = -uh_x + c(x) y(t - D2) + \int_x^1 f(x,y) uh(y,t) dy + p(x) (y(t) - uh(1,t))
//     uh(0,t) = U(t - D1),   uh(x,0) = 0
//
// c, f, D1, D2 the controller's (design) model; p(x) = -P(x,1) from the solver's observer
// gain (pide::solver::ObserverGain, with its own tests); y the outlet samples the controller
// received (noise and faults included, a non-finite one holds the last finite one), read
// between samples by linear interpolation (measured_outlet.hpp) and before t = 0 from the
// known outlet history; U the applied input of the loop (input_line.hpp, its jumps tracked).
// It is integrated by the plant simulator's own scheme in observer mode (plant.hpp: exact
// transport, trapezoid along the characteristics, implicit sweep from x = 1) on the plant's
// grid, and after each sample stepped to the plant's time. It shares nothing with the
// discrete observer of gains_gen (pide::solver::OutletObserver, whose impulse responses
// are the controller's filters) but the gain P.
//
// With exact delays e = u - uh obeys e_t = -e_x + \int_x^1 f e dy - p(x) e(1,t), e(0,t) = 0,
// which is zero for t >= 1; what remains is the discretisation (second order when T is
// one plant step) and the interpolation of y between samples (O(T^2) while y is smooth).
//
//     error_norm = ( h sum_{i<N} ((u_i - uh_i)^2 + (u_{i+1} - uh_{i+1})^2) / 2 )^(1/2)
//
// Storage: a Plant in observer mode (the plant's vectors, N + 1 each) and every sample of y.
#pragma once

#include "pide/sim/measured_outlet.hpp"
#include "pide/sim/plant.hpp"
#include "pide/sim/plant_model.hpp"

#include <cstddef>
#include <functional>
#include <memory>

namespace pide::sim {

class InputLine;

/// What the reference observer needs besides the loop: the design model and the gain.
struct ReferenceObserverSpec {
    PlantModel model;                    ///< c, f and the controller's (design) delays
    std::function<double(double)> gain;  ///< p(x) = -P(x, 1)
};

class ReferenceObserver {
public:
    /// outlet_history: y(tau) for tau < 0 (the known outlet history). Throws std::invalid_argument
    /// on an unusable grid, delays or gain.
    ReferenceObserver(const ReferenceObserverSpec& spec, std::size_t grid, double period_s,
                      std::function<double(double)> outlet_history);

    /// Takes sample y_k (the samples come in order, k = 0, 1, ...) and steps the estimate to
    /// plant_time_s (the loop's plant time at that sample), reading the inlet U(t - D1) from input.
    void update(double outlet_sample, const InputLine& input, double plant_time_s);

    /// ||u - uh|| over [0, 1] on the common grid (plant.grid() must be this grid).
    double error_norm(const Plant& plant) const;

    /// The estimate uh (after the first update()).
    const Plant& estimate() const { return *estimate_; }

private:
    ReferenceObserverSpec spec_;
    std::size_t grid_;
    std::shared_ptr<MeasuredOutlet> measured_;
    std::unique_ptr<Plant> estimate_;
    double last_finite_ = 0.0;
};

}  // namespace pide::sim
