// pide/sim/input_line.hpp - the applied input U(t) under a zero-order hold.
//
//     U(t) = U_k            for t in [k T, (k+1) T),  k = 0, 1, ...  (pushed by the loop)
//     U(t) = history(t)     for t < 0                                (initial input history)
//     step k at t = k T: jump U_k - U_{k-1}   (U_{-1} = history(0-))
//
// The plant reads it at t - D1 (any true D1, no interpolation needed). Times
// within kTieTolerance periods of a step are the step: the hold is
// right-continuous there, as for a true D1 a little shorter than k T away
// (docs/numerics.md section 6: the mean of both sides would be a two-tap
// filter that only an exact tie has). A step whose newer value is not held yet
// (D1 below the tolerance) reads the older value, with no jump.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace pide::sim {

struct HoldStep {
    double jump = 0.0;    ///< U(t+) - U(t-)
    double time_s = 0.0;  ///< k T
};

/// What a plant step (to - step, to] lets into the inlet: U(to), and the hold's jump in it with
/// its age in plant steps (0: at to, which a step within kTieTolerance periods of to is).
struct InletStep {
    double value = 0.0;
    double jump = 0.0;
    double age = 0.0;
};

class InputLine {
public:
    InputLine(double period_s, std::function<double(double)> history);

    /// Appends U_k for the next period (the first push is k = 0).
    void push(double value);
    double value_at(double t_s) const;
    /// Whether value_at(t_s) is known already: t_s before the step to the first value not
    /// pushed yet (or within its tie, which reads the older side).
    bool known_at(double t_s) const;
    /// The step of the hold in (from, to] (to within the tolerance), if any; the plant tracks it.
    std::optional<HoldStep> step_between(double from_s, double to_s) const;
    /// The inlet over the plant step (to_s - step_s, to_s] (Plant::step's arguments).
    InletStep inlet_step(double to_s, double step_s) const;
    void scale(double factor);
    /// \int_{t_now - window}^{t_now} U^2 dt, t_now = count T: the held values, then the
    /// history at tau = -T, -2T, ... (ceil(window/T) periods of T in all).
    double energy_over_window(double window_s) const;
    std::size_t count() const { return values_.size(); }

    /// Times within this many periods of a step of the hold count as the step.
    static constexpr double kTieTolerance = 1e-9;

private:
    double held(std::size_t k) const;
    double older_side(std::size_t k) const;
    std::optional<std::size_t> step_index(double t_s) const;

    double period_s_;
    std::function<double(double)> history_;
    double history_scale_ = 1.0;
    std::vector<double> values_;
};

}  // namespace pide::sim
