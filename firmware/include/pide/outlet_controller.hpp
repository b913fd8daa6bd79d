// pide/outlet_controller.hpp - the fixed-size controller for a gains header
// generated with `feedback = outlet`: one outlet sample y(t_k) = u(1, t_k) in,
// the input to apply out.
//
//     pide::OutletController<my_plant::Gains> controller;
//     float u = controller.step(y);
//
// The observer plus the law is two FIR filters (docs/numerics.md section 7),
// with the implicit lag-0 input term solved exactly:
//
//     z_k = y_k - (U_{k-N_o} - U_{k-N_o-1}) / 2,      N_o = outlet_jump_lag = (1 + D1)/T
//     U_k (1 - k_u[0]) = sum_{l<L_y} k_y[l] z_{k-l} + sum_{1<=l<L_u} k_u[l] U_{k-l}
//
// z_k is the outlet sample with half the held input's jump that reaches the
// outlet at t_k taken out (the mean of its two sides): in these coordinates the
// input filter spans 2 + D1 (+ T) instead of 2 + D1 + D2. It is the
// state-feedback step of controller_core.hpp with no sensor rows: the outlet
// ring holds z (k_y), formed from the held sample and the input ring, which
// holds the applied U (k_u[1..], lags 1..L_u-1 >= N_o + 1), so the fault
// handling (a bad y holds the last good one and never enters the history;
// safe_output after max_bad_outlet_steps), the output filter, the saturation,
// reset(), preload() and the status are the same code. The storage is that of
// compiled_controller.hpp (both filters in flash, zero-padded to blocks of 8),
// the API that of controller_front_end.hpp; the
// object holds the rings and the step's state (RAM):
//
//     outlet_history_ [L_y + 7]   input_history_ [L_u - 1 + 7]   empty sensor ring [7]   core
//
// A header that breaks the contract, or one for state feedback, fails to
// compile with a static_assert naming the rule.
#pragma once

#include <type_traits>

#include "pide/compiled_controller.hpp"
#include "pide/gains_header.hpp"

namespace pide {

template <class Gains, class Scalar = detail::table_scalar_t<Gains>>
class OutletController : public CompiledController<Gains, Scalar> {
    static constexpr GainsCheck kContract = detail::check_header<Gains>();
    static_assert(detail::header_obeys_contract<kContract.rule, kContract.table>());
    static_assert(!kContract.ok() || detail::header_settings<Gains>().feedback == Feedback::outlet,
                  "pide::OutletController: the gains header is for state feedback (feedback = state): "
                  "use pide::Controller (pide/controller.hpp)");
    static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                  "pide::OutletController: Scalar must be float or double");

public:
    /// N_o: the outlet ring holds y_k - (U_{k-N_o} - U_{k-N_o-1})/2.
    static constexpr std::size_t kOutletJumpLag = OutletController::law_tables().outlet_jump_lag;

    OutletController() noexcept = default;

    /// y = u(1, t_k). Returns the input to apply for the next period.
    Scalar step(Scalar outlet_sample) noexcept { return this->step_samples(&outlet_sample); }
};

}  // namespace pide
