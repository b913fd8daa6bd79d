// The state-feedback law's error budget: the law term by term, each term either
// sampled (what the controller computes from its samples and tables) or exact
// (from the plant's fine state, the solved kernels and the held input):
//
//     U = S + O + I,   S(t) = \int_0^1 J(1,y) u(y,t) dy
//                      O(t) = \int_0^D2 (1/D2) G(1, 1 - s/D2) u(1, t - s) ds
//                      I(t) = \int_0^D1 J(s/D1, 0) U(t - s) ds
//
// sampled:   U_k = g (A_s + A_o + A_i + E), the controller's sums in double:
//            A_s over the sensor rows of means z, A_o over the outlet means plus
//            E = sum_m w_m h (the jump correction: one-sided ends), A_i over U_{k-1}, U_{k-2}, ...,
//            g = 1/(1 - c_0) (controller_core.hpp; checked against it to 1e-12), or with
//            one part of the hold-midpoint law reverted (Variant's flags), or with the
//            jumps' first moment added: sum_m (A_m - B_m) h_m over the line's nodes eta_m = m T,
//            A_m, B_m = \int Jx over [eta_m, eta_m + T/2], [eta_m + T/2, eta_m + T] (the
//            staircase's two sides in the cell the rule weighs as T Jx(eta_m + T/2) z_m)
// exact_now: the term at t_k (I: the held input over [t_k - D1, t_k), no lag 0)
// exact_mid: the term at t_k + T/2, the middle of the hold (S, O: the plant advanced by
//            T/2 with the inputs already applied, which is all it needs since D1 > T/2;
//            I: implicit in U_k over [t_k, t_k + T/2], solved as a scalar)
//
// The exact integrals use 2-point Gauss on every plant cell (the field and the outlet
// linear between plant nodes, the jumps on the nodes, each cell on its own sides),
// 4-point Gauss per period for the held input. T/2, D1 and D2 must be whole plant
// steps, and T whole for D1 (hold_midpoint_fits); the plant grid is the run's default
// one, doubled until T/2 is whole.
//
// m1 = max ||u|| over [1 + D1 + D2 + 1, t_end] / peak, and the input residual
// max |U| over [1 + D2, t_end] / max |U| (host_sim's max_after_transit_over_peak,
// max_input_after_over_peak).
#pragma once

#include "pide/gains/config.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace pide::sim::budget {

enum class Term { sampled, exact_now, exact_mid };

struct Variant {
    Term spatial = Term::sampled;
    Term outlet = Term::sampled;
    Term input = Term::sampled;
    // Parts of the sampled law reverted in the copy (hold_midpoint, docs/numerics.md section 8):
    bool past_held = false;       ///< the continuous past read as held (its samples, their half differences)
    bool rule_input = false;      ///< the input term on the configuration's rule instead of the hold's cells
    bool no_window_ends = false;  ///< the source windows' ends on means (jump correction: (c) only)
    // An addition the firmware does not make ((1 + D2)/T more taps per step):
    bool first_moment = false;  ///< the jumps' first moment on the line (header comment)

    bool changes_the_law() const { return past_held || rule_input || no_window_ends || first_moment; }
};

/// Every term of one step, sampled and exact (run_budget with record_terms).
struct TermRow {
    double t_s = 0.0, applied = 0.0;
    double spatial = 0.0, outlet = 0.0, input = 0.0;  ///< sampled: A_s, A_o + E, A_i + c_0 U_k
    double spatial_now = 0.0, outlet_now = 0.0, input_now = 0.0;
    double spatial_mid = 0.0, outlet_mid = 0.0, input_mid = 0.0;  ///< input_mid with the applied U_k
};

struct BudgetRun {
    double m1 = 0.0;
    double input_residual = 0.0;
    /// All terms sampled: max |U_copy - U_controller| / max |U| (the copy is the controller's law).
    double copy_error = 0.0;
    std::size_t plant_grid = 0;
    std::vector<TermRow> terms;  ///< with record_terms
};

/// Runs the loop of config (state feedback) with the law of variant to t_end_s.
/// Throws std::invalid_argument when T/2, D1 or D2 are not whole plant steps.
BudgetRun run_budget(const pide::gains::Config& config, const Variant& variant, double t_end_s = 30.0,
                     std::optional<std::size_t> plant_grid = std::nullopt, bool record_terms = false);

/// "sampled" / "exact at t_k" / "exact at t_k + T/2".
std::string term_name(Term term);

}  // namespace pide::sim::budget
