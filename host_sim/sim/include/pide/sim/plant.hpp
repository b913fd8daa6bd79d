// pide/sim/plant.hpp - the plant integrator: exact transport plus implicit trapezoid source.
//
// Grid x_i = i h, h = 1/N, i = 0..N, time step dt = h, so transport is an exact
// shift along the characteristics. With the source
//
//     S_i^n = c(x_i) u(1, t_n - D2) + h [ f_ii u_i/2 + sum_{i<j<N} f_ij u_j + f_iN u_N/2 ]^n
//
// one step is the trapezoid rule along the characteristic into (x_i, t_{n+1}):
//
//     u_i^{n+1} = u_{i-1}^n + (h/2) (S_{i-1}^n + S_i^{n+1}),     u_0^{n+1} = inlet
//
// S_i^{n+1} needs u^{n+1} at x_j >= x_i only, so the sweep runs from i = N down to
// 1 and solves the diagonal term as a scalar: second order in space and time.
// The delayed outlet comes from an interpolated delay line (any D2 >= h).
// The integral is a dense row dot product (O(N^2) per step) or, when f is
// numerically low-rank, a running suffix sum per rank (O(rank N) per step).
//
// Storage: u_, source_ (length N+1, node i at index i), f samples (N+1)^2 row-major
// or rank x (N+1) factors, the outlet ring of OutletLine.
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

class Plant {
public:
    /// initial_field: u(x, 0); outlet_history: u(1, tau) for tau in [-D2, 0).
    Plant(const PlantModel& model, std::size_t grid, const std::function<double(double)>& initial_field,
          std::function<double(double)> outlet_history, KernelPath path = KernelPath::automatic);

    /// Advances t -> t + h with u(0, t + h) = inlet_value.
    void step(double inlet_value);

    std::size_t grid() const { return grid_; }
    double step_s() const { return step_s_; }
    std::size_t steps_done() const { return steps_; }
    double time_s() const { return static_cast<double>(steps_) * step_s_; }
    std::span<const double> field() const { return u_; }
    double outlet() const { return u_[grid_]; }
    /// u(x, t) by linear interpolation between nodes.
    double value_at(double x) const;
    /// L2 norm of u over [0, 1] (trapezoid on the nodes).
    double l2_norm() const;
    /// ||u||^2 plus \int_{t-D2}^t u(1,tau)^2 dtau: the plant part of the loop state.
    double state_energy() const;
    /// Multiplies the whole plant state (field, source, outlet line) by factor.
    void scale(double factor);
    /// 0 when the dense path is used.
    std::size_t kernel_rank() const { return low_rank_ ? factors_.rank : 0; }

private:
    void initial_source();
    double update_node(std::size_t i, double rest, double delayed, double inlet_value);
    void sweep_dense(double inlet_value, double delayed);
    void sweep_low_rank(double inlet_value, double delayed);
    double delayed_outlet(double t_s) const;

    std::size_t grid_;
    double step_s_;
    double state_delay_s_;
    std::size_t steps_ = 0;
    std::vector<double> u_, u_next_, source_, source_next_;
    std::vector<double> c_;          ///< c(x_i)
    std::vector<double> f_diagonal_; ///< f(x_i, x_i)
    std::vector<double> implicit_scale_;  ///< 1 / (1 - h^2 f_ii / 4)
    bool low_rank_ = false;
    std::vector<double> f_dense_;    ///< (N+1)^2, used when !low_rank_
    KernelFactors factors_;          ///< used when low_rank_
    std::vector<double> suffix_;     ///< per rank: sum_{j > i} w_j b_r(x_j) u_j^{n+1}
    OutletLine outlet_line_;
};

}  // namespace pide::sim
