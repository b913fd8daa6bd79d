// pide/solver/outlet_observer.hpp - the discrete outlet observer and the control law on its estimate.
//
// Grid x_i = i T, i = 0..N, N = 1/T (whole), time t_k = k T: transport is exact (CFL 1).
// Both delays must be whole numbers of periods, d1 = D1/T, d2 = D2/T. The observer
// (pide/solver/observer_gain.hpp) is integrated with the trapezoid rule along the
// characteristics, implicit in the new time level:
//
//     uh_0^k = U_{k-d1}
//     uh_i^k = uh_{i-1}^{k-1} + (T/2) (S_{i-1}^{k-1} + S_i^k),   i = 1..N
//     S_i^k  = c_i (y_{k-d2} - J_N^{k-d2}/2) + T [f_ii (uh_i - J_i)/2 + sum_{i<j<N} f_ij (uh_j - J_j/2) + f_iN uh_N/2]^k
//              + p_i (y_k - uh_N^k)
//
// The plant's input is held, U(t) = U_m on [t_m, t_{m+1}), so u jumps across the
// characteristic that left x = 0 at t_m + D1, by J = U_m - U_{m-1}; every node of this grid
// sits on one, J_i^k = U_{k-i-d1} - U_{k-i-d1-1}, and the jump is constant along it. A node
// holds the newer side (what a sensor there reads, and the measured y); the integral takes
// each cell with the sides facing it (mean uh_j - J_j/2 inside, the older side uh_i - J_i at
// x_i) and the delayed outlet its mean, as the plant simulator does (host_sim plant.hpp).
// Without this (track_input_jumps = false) the one-sided values make the estimate first
// order in T once the loop is closed.
//
// Outlet coordinates (ObserverOptions::outlet). The outlet sample y_k is the newer side of
// the outlet's jump J_out(k) = U_{k-N-d1} - U_{k-N-d1-1}; jump_corrected (the default) takes
// instead its mean
//
//     z_k = y_k - J_out(k)/2
//
// and adds the half jump back (y_k = z_k + J_out(k)/2) for the injection, the one place y
// enters raw. The delayed outlet y_{k-d2} - J_out(k-d2)/2 above is z_{k-d2} itself, and so
// are the law's inner outlet lags below, so in (z, U) the input reaches the estimate only
// through the inlet, the jumps along the inlet's characteristic and the injection's
// J_out(k): U lags up to 2N + d1 + 1 (the estimate forgets in N steps), against
// 2N + d1 + d2 in (y, U), where the delayed outlet's jump is remembered N steps more.
// law_on_outlet_means (the default) also reads the law's oldest outlet lag d2 as its mean
// z where the raw law reads the newer side y (hold law; every lag of the firmware
// sampling): one cell of the outlet integral changes by o_d2 J/2 = O(T |J|), and U at lag
// N + d1 + d2 + 1 leaves the law.
//
// S_i^k needs uh^k at x_j >= x_i only: the sweep runs from i = N down (the node's own
// trapezoid weight, and p_N at i = N, solved as scalars), O(N^2) per step, O(r N) when
// f = sum_r a_r(x) b_r(y) (running sums from the outlet). The law's coefficients are the
// firmware's (pide/law_tables.hpp) with its quadrature rule on the observer grid:
//
//     L = sum_{i=0}^{N} s_i v_i + sum_{l=0}^{d2} o_l z_l + sum_{l=0}^{d1} c_l w_l
//     s_i = T w_i J(1, x_i)      (w: rule weights over N intervals, pide/spatial_quadrature.hpp)
//     o_l = delay_coefficient(D2 quadrature, scale 1/D2, G(1, 1 - lT/D2))
//     c_l = delay_coefficient(D1 quadrature, scale 1,    J(lT/D1, 0))
//
// with the tables of pide::solver::sample_tables (N_o = N + 1 nodes, no reconstruction),
// v the field (the estimate), z the outlet history (measured), w the input history.
// Two samplings (ObserverOptions::law):
//
//   firmware  at t_k on node values, v = uh^k, z_l = y_{k-l}, w_l = U_{k-l}: U_k enters
//             with c_0 (the firmware's implicit term), R_k = L.
//   hold      U_k is held over [t_k, t_{k+1}), so it is set to the law's mean over the hold,
//             R_k = (L(t_k^-) + L(t_{k+1}^-))/2, each on the one-sided values the integrals
//             need at the jumps: at t_m^-, v_0 = uh_0 - J_0 (x = 0+), v_i = uh_i - J_i/2,
//             v_N = uh_N; z_0 = y_m - J_out(m) (u(1, t_m^-)), z_l = y_{m-l} - J_out(m-l)/2,
//             z_d2 = y_{m-d2} (its mean y_{m-d2} - J_out(m-d2)/2 with law_on_outlet_means); w_0 = U_{m-1}, w_l = (U_{m-l} + U_{m-l-1})/2, w_d1 = U_{m-d1}
//             (J_out(m) = U_{m-N-d1} - U_{m-N-d1-1}). L(t_{k+1}^-) uses the estimate one
//             step ahead with zero innovation and y_{k+1} its outlet value; U_k enters it
//             with c_0 + c_1/2 (c_0 + c_1 when d1 = 1), so R_k has U_k with half of that.
//
// control() returns U_k = (R_k - a U_k)/(1 - a), a = implicit_weight(); advance() takes U_k
// as given and returns R_k.
//
// Memory: f as an (N+1) x (N+1) row-major table (row i = f(x_i, .), the part j >= i used)
// or rank x (N+1) factors; uh, S, c, p, the means, the jumps, the spatial weights and the
// step-ahead buffers N+1 each; the outlet history is a ring of d2 + 1 raw samples y (in
// both coordinates), the input history of d2 + N + d1 + 2 (the outlet's jump at lag d2) or
// d1 + 1 without jump tracking.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "pide/gains_format.hpp"
#include "pide/solver/kernel_solution.hpp"
#include "pide/solver/low_rank.hpp"
#include "pide/solver/observer_gain.hpp"

namespace pide::solver {

/// How the law is sampled (see the header comment).
enum class OutletLawSampling {
    firmware,  ///< the firmware's evaluation at t_k on node values, U_k at lag 0 (pide/law_tables.hpp)
    hold,      ///< the same coefficients on the held input's one-sided values, averaged over [t_k, t_{k+1}]
};

/// What advance() and control() take as the outlet sample (see the header comment).
enum class OutletCoordinates {
    raw,             ///< y_k = u(1, t_k), the newer side of the outlet's jump
    jump_corrected,  ///< z_k = y_k - J_out(k)/2, the mean of the two sides (needs track_input_jumps)
};

struct ObserverOptions {
    bool allow_low_rank = true;         ///< separable f on the observer grid: O(r N) per step
    double low_rank_tolerance = 1e-12;  ///< relative to max |f| on the observer nodes
    bool track_input_jumps = true;      ///< the held input's steps: mean values in the integral and c term
    OutletLawSampling law = OutletLawSampling::hold;  ///< hold needs track_input_jumps
    OutletCoordinates outlet = OutletCoordinates::jump_corrected;
    bool law_on_outlet_means =
        true;  ///< the law reads z where it would read the newer side y (needs track_input_jumps)
};

/// The law's coefficients on the observer grid (the three sums above).
struct OutletLawWeights {
    std::vector<double> spatial;  ///< s_i, i = 0..N
    std::vector<double> outlet;   ///< o_l, l = 0..d2
    std::vector<double> input;    ///< c_l, l = 0..d1 (c_0 the implicit term)
};

/// Sample ring: at(l) is the l-th newest value pushed (0 before any push).
class SampleRing {
public:
    explicit SampleRing(std::size_t length = 1) : values_(length, 0.0) {}
    void push(double value) {
        head_ = head_ == 0 ? values_.size() - 1 : head_ - 1;
        values_[head_] = value;
    }
    double at(std::size_t lag) const { return values_[(head_ + lag) % values_.size()]; }
    std::size_t length() const { return values_.size(); }
    void clear();

private:
    std::vector<double> values_;
    std::size_t head_ = 0;
};

class OutletObserver {
public:
    /// Throws std::invalid_argument when 1/T, D1/T or D2/T is not whole (within
    /// pide::layout::kWholeTolerance), when N < 2, or when the gain was solved for other delays.
    OutletObserver(const KernelSolution& solution, const ObserverGain& gain, double period_s, Quadrature rule,
                   const ObserverOptions& options = {});

    std::size_t grid() const { return grid_; }
    double period_s() const { return period_s_; }
    std::size_t input_delay_steps() const { return input_steps_; }
    std::size_t state_delay_steps() const { return state_steps_; }
    /// Rank of f on the observer grid, 0 on the dense path.
    std::size_t rank() const { return low_rank_ ? low_rank_->rank : 0; }
    const OutletLawWeights& law() const { return law_; }
    OutletLawSampling law_sampling() const { return law_sampling_; }
    bool tracks_input_jumps() const { return track_jumps_; }
    OutletCoordinates outlet_coordinates() const { return coordinates_; }
    bool law_on_outlet_means() const { return law_on_means_; }
    /// N_o = N + d1: the outlet sample at t_k carries the jump U_{k-N_o} - U_{k-N_o-1}.
    std::size_t outlet_jump_lag() const { return grid_ + input_steps_; }
    /// The weight of U_k in the value advance() returns (firmware: c_0).
    double implicit_weight() const;
    /// p(x_i) as the observer uses it.
    std::span<const double> injection() const { return injection_; }

    /// Zero estimate, zero histories.
    void reset();
    /// reset(), then U_{-l} = input(l) and y_{-l} = outlet(l) for l >= 1 (lags the
    /// observer or the law reads; raw samples y in both coordinates); the estimate stays 0
    /// and the source S^{-1} is that of a zero estimate with these histories.
    void preload(const std::function<double(std::size_t lag)>& input,
                 const std::function<double(std::size_t lag)>& outlet);

    /// Advances the estimate to t_k with the outlet sample (z_k or y_k, outlet_coordinates())
    /// and returns R_k with U_k = input.
    double advance(double outlet_sample, double input);
    /// Advances with the outlet sample and returns U_k solved from the implicit law (pushed into the history).
    double control(double outlet_sample);

    /// uh(x_i, t_k), i = 0..N, after the last advance.
    std::span<const double> estimate() const { return estimate_; }

private:
    struct SweepInput {
        double inlet = 0.0;            ///< uh_0 of the new level
        const double* jump = nullptr;  ///< J_i of the new level
        double delayed = 0.0;          ///< the outlet's mean at t - D2
        bool zero_innovation = false;
        double outlet_sample = 0.0;  ///< y of the new level (unless zero_innovation)
    };
    void sweep(const SweepInput& in, const double* old_estimate, const double* old_source, double* next, double* mean,
               double* source) const;
    double past_input(std::size_t lag) const;  ///< U_{k-lag}, lag >= 1, during step k
    double input_jump(std::size_t lag) const;  ///< U_{k-lag} - U_{k-lag-1} (0 without jump tracking)
    double law_outlet(std::size_t history_lag,
                      std::size_t jump_lag) const;                     ///< y or z of the law (law_on_outlet_means)
    void sample_law(const KernelSolution& solution, Quadrature rule);  ///< law_ from the tables at T
    void sample_plant(const ObserverGain& gain, const ObserverOptions& options);  ///< c, p and f on the nodes
    void step_estimate(double outlet_sample);
    double firmware_law_without_input_lag0() const;
    double hold_law_without_input_now();
    double law_without_input_now();

    std::size_t grid_;
    double period_s_;
    std::size_t input_steps_;
    std::size_t state_steps_;
    OutletLawWeights law_;
    std::vector<double> c_nodes_;
    std::vector<double> injection_;
    std::vector<double> f_rows_;  ///< dense path: f_rows_[i (N+1) + j] = f(x_i, y_j)
    std::optional<LowRank> low_rank_;
    std::vector<double> f_diagonal_;       ///< f(x_i, x_i) as the integral sees it
    std::vector<double> implicit_factor_;  ///< 1 / (1 - T^2 f_ii / 4)
    std::vector<double> estimate_, estimate_next_, source_, source_next_;
    std::vector<double> mean_;  ///< uh_j - J_j/2 of the level being swept
    std::vector<double> jump_;  ///< J_j of the step
    std::vector<double> jump_next_, predicted_, predicted_mean_, predicted_source_;  ///< the hold law's step ahead
    bool track_jumps_ = true;
    OutletLawSampling law_sampling_ = OutletLawSampling::firmware;
    OutletCoordinates coordinates_ = OutletCoordinates::raw;
    bool law_on_means_ = false;
    SampleRing
        outlet_history_;  ///< y_{k-l} after the push of y_k (reconstructed from z_k in jump-corrected coordinates)
    SampleRing input_history_;  ///< U_{k-1-l} during a step, U_{k-l} after it
};

}  // namespace pide::solver
