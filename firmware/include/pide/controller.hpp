// pide/controller.hpp - the fixed-size state-feedback controller for one
// generated gains header.
//
//     pide::Controller<pide_case_i::Gains> controller;     // Scalar = the tables' type
//     float u = controller.step(samples);                   // samples[M]: u(y_j, t_k), last = u(1, t_k)
//
// The storage (coefficients in flash, rings in RAM) is that of
// compiled_controller.hpp, the API that of controller_front_end.hpp; this
// class adds step() on the M sensor samples and the checks of the header.
//
// A header that breaks a rule of the contract (pide::check_gains in
// gains_format.hpp), or whose spatial grid exceeds kMaxCompileTimeSpatialNodes,
// fails to compile with a static_assert; the instantiation it reports names
// the rule (pide::GainsRule) and the table.
#pragma once

#include <array>
#include <type_traits>

#include "pide/compiled_controller.hpp"
#include "pide/gains_header.hpp"

namespace pide {

template <class Gains, class Scalar = detail::table_scalar_t<Gains>>
class Controller : public CompiledController<Gains, Scalar> {
    static constexpr GainsCheck kContract = detail::compile_time_contract<Gains>();
    static_assert(detail::header_obeys_contract<kContract.rule, kContract.table>());
    static_assert(!kContract.ok() || detail::header_settings<Gains>().feedback == Feedback::state,
                  "pide::Controller: the gains header is for outlet feedback (feedback = outlet): "
                  "use pide::OutletController (pide/outlet_controller.hpp)");
    static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                  "pide::Controller: Scalar must be float or double");
    static_assert(detail::within_compile_time_budget<Gains>(),
                  "pide::Controller: more than pide::kMaxCompileTimeSpatialNodes spatial intervals "
                  "(sensor_count - 1) * reconstruction_factor: the compile-time coefficient build would "
                  "exceed the compiler's constexpr operation limit; use fewer sensors or a longer period, "
                  "or pide::RuntimeController");

public:
    Controller() noexcept = default;

    /// samples[j] = u(y_j, t_k), j = 0..sensor_count-1 (the last is the outlet u(1, t_k)).
    /// Returns the input to apply for the next period.
    Scalar step(const Scalar* samples) noexcept { return this->step_samples(samples); }
    Scalar step(const std::array<Scalar, Controller::kSensorCount>& samples) noexcept { return step(samples.data()); }
};

}  // namespace pide
