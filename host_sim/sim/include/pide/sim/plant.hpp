// pide/sim/plant.hpp - the plant integrator: exact transport plus implicit trapezoid source.
//
// Grid x_i = i h, h = 1/N, i = 0..N, time step dt = h, so transport is an exact
// shift along the characteristics. The held input makes u jump across the
// characteristics that left x = 0 at a step of the hold; a jump J is constant
// along its characteristic (the source is continuous in x), so the plant
// carries J_i = u(x_i-) - u(x_i+) with the node (0 elsewhere). The node holds
// the newer side u(x_i-), which is what a sensor there reads. With the source
//
//     S_i^n = c(x_i) m_out(t_n - D2) + h [ f_ii (u_i - J_i)/2 + sum_{i<j<N} f_ij m_j + f_iN u_N/2 ]^n
//     m_j = u_j - J_j/2 (the mean of both sides),  m_out = the outlet's mean, from its delay line
//
// one step is the trapezoid rule along the characteristic into (x_i, t_{n+1}):
//
//     u_i^{n+1} = u_{i-1}^n + (h/2) (S_{i-1}^n + S_i^{n+1}),   J_i^{n+1} = J_{i-1}^n,
//     u_0^{n+1} = inlet,  J_0^{n+1} = inlet jump
//
// S_i^{n+1} needs u^{n+1} at x_j >= x_i only, so the sweep runs from i = N down to
// 1 and solves the diagonal term as a scalar. Second order in space and time
// when the input's steps fall on nodes (T a whole number of steps, D1 on the
// grid); a step between nodes (D1 off the grid) leaves an O(h) error.
// The delayed outlet comes from an interpolated delay line (any D2 >= h).
// The integral is a dense row dot product over the triangle y >= x (O(N^2) per
// step) or, when f is numerically low-rank, a running suffix sum per rank,
// S_r(i) = sum_{i<j<N} b_r(x_j) m_j + b_r(1) u_N/2. With rank one the sweep is
// the affine recurrence S(i-1) = G_i S(i) + b_i (P_i - J_i/2),
// G_i = 1 + 2 h^2 a_i b_i/(4 - h^2 f_ii), P_i the part of u_i^{n+1} known before
// the sweep (O(N) per step), run four nodes per multiply-add on the dependency chain.
//
// Observer mode (the second constructor, OutletInjection): the same scheme for
//
//     uh_t = -uh_x + c(x) y(t - D2) + \int_x^1 f uh dy + p(x) (y(t) - uh(1, t)),   uh(0, t) = inlet
//
// with y a measurement read at any time: the source's c term takes y(t - D2)
// (OutletInjection::delayed_measurement) instead of the own delayed outlet, and
// gains the injection p_i v^n, v = y - uh_N.
// Node N goes first, implicit in its own injection,
//     uh_N^{n+1} = (uh_{N-1}^n + (h/2)(S_{N-1}^n + c_N y(t_{n+1} - D2) + p_N y(t_{n+1}))) / (1 + h p_N / 2),
// after which v^{n+1} is known and the sweep is the plant's with the known part
// c_i y(t_{n+1} - D2) + p_i v^{n+1} in place of c_i m_out.
//
// Storage: u_, source_, jump_ (length N+1, node i at index i), f as a
// KernelTriangle ((N+1)(N+2)/2) or rank x (N+1) factors, the outlet ring of OutletLine.
#pragma once

#include "pide/sim/kernel_factors.hpp"
#include "pide/sim/outlet_line.hpp"
#include "pide/sim/plant_model.hpp"

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace pide::sim {

enum class KernelPath { automatic, dense, low_rank };

/// Observer mode: the delayed-outlet term and an output injection driven by a measurement.
struct OutletInjection {
    std::function<double(double)> gain;         ///< p(x), x in [0, 1]
    std::function<double(double)> measurement;  ///< y(t), read at t_{n+1} (the newer side at a jump)
    /// y(t) for the delayed term, read at t_{n+1} - D2 (t < 0: the history): at a jump the
    /// mean of both sides, as the plant's own outlet line holds it; empty: measurement.
    std::function<double(double)> delayed_measurement;
};

class Plant {
public:
    /// initial_field: u(x, 0); outlet_history: u(1, tau) for tau in [-D2, 0).
    Plant(const PlantModel& model, std::size_t grid, const std::function<double(double)>& initial_field,
          std::function<double(double)> outlet_history, KernelPath path = KernelPath::automatic);

    /// Observer mode (see the header comment): starts from initial_field, driven by injection.
    Plant(const PlantModel& model, std::size_t grid, const std::function<double(double)>& initial_field,
          OutletInjection injection, KernelPath path = KernelPath::automatic);

    /// Advances t -> t + h with u(0, t + h) = inlet_value. When the inlet stepped by inlet_jump
    /// at t + h - jump_age h (jump_age in [0, 1); 0: exactly at t + h), the plant tracks that jump.
    void step(double inlet_value, double inlet_jump = 0.0, double jump_age = 0.0);

    std::size_t grid() const { return grid_; }
    double step_s() const { return step_s_; }
    std::size_t steps_done() const { return steps_; }
    double time_s() const { return static_cast<double>(steps_) * step_s_; }
    std::span<const double> field() const { return u_; }
    double outlet() const { return u_[grid_]; }
    /// J_i = u(x_i-) - u(x_i+) when the jump sits on node i (jump_offsets()[i] = -J_i/2), 0 if none.
    std::span<const double> jumps() const { return jump_; }
    /// o_i = (phi_i - 1/2) J_i: the jump sits at x_i + phi_i h.
    std::span<const double> jump_offsets() const { return offset_; }
    /// u(x, t) by linear interpolation between nodes.
    double value_at(double x) const;
    /// L2 norm of u over [0, 1] (trapezoid on the nodes, each interval with the sides facing it).
    double l2_norm() const;
    /// ||u||^2 plus \int_{t-D2}^t u(1,tau)^2 dtau: the plant part of the loop state.
    double state_energy() const;
    /// Multiplies the whole plant state (field, source, outlet line) by factor.
    void scale(double factor);
    /// 0 when the dense path is used.
    std::size_t kernel_rank() const { return low_rank_ ? factors_.rank : 0; }

private:
    void initial_source();
    double update_node(std::size_t i, double rest, const double* c, double delayed, double inlet_value);
    void sweep_dense(double inlet_value, const double* c, double delayed);
    void sweep_low_rank(double inlet_value, const double* c, double delayed);
    void sweep_rank_one(double inlet_value, const double* c, double delayed);
    double delayed_outlet(double t_s) const;

    std::size_t grid_;
    double step_s_;
    double state_delay_s_;
    std::size_t steps_ = 0;
    std::vector<double> u_, u_next_, source_, source_next_;
    double start_jump_ = 0.0;  ///< jump of the delayed outlet at the current step's start (outlet_line.hpp)
    std::vector<double> jump_, jump_next_;      ///< J_i: a jump of u at x_i + phi_i h, 0 if none
    std::vector<double> offset_, offset_next_;  ///< o_i = (phi_i - 1/2) J_i
    std::vector<double> mean_next_;             ///< dense sweep: m_i = u_i + o_i at n+1
    std::vector<double> c_;                     ///< c(x_i)
    std::vector<double> f_diagonal_;            ///< f(x_i, x_i)
    std::vector<double> implicit_scale_;        ///< 1 / (1 - h^2 f_ii / 4)
    bool low_rank_ = false;
    KernelTriangle f_dense_;          ///< used when !low_rank_
    KernelFactors factors_;           ///< used when low_rank_
    std::vector<double> suffix_;      ///< per rank: sum_{j > i} w_j b_r(x_j) u_j^{n+1}
    std::vector<double> known_part_;  ///< rank one: P_i of the current sweep
    std::vector<double> drive_;       ///< rank one: b_i (P_i + o_i)
    std::vector<double> chain_;       ///< rank one: S(i) of the current sweep
    std::vector<double> growth_;      ///< rank one: G_i
    std::vector<double> coupling_;    ///< rank one: 2 h^2 a_i/(4 - h^2 f_ii), so u_i = P_i + coupling_i S(i)
    OutletLine outlet_line_;
    std::function<double(double)> measurement_;          ///< observer mode: y(t); empty for the plant
    std::function<double(double)> delayed_measurement_;  ///< observer mode: y(t) for the c term
    std::vector<double> injection_;                      ///< observer mode: p(x_i)
    std::vector<double> known_;                          ///< observer mode: c_i y(t - D2) + p_i v of the step
};

}  // namespace pide::sim
