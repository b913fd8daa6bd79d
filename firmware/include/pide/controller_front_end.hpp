// pide/controller_front_end.hpp - the public API of every controller, written
// once (C++17, no allocation): pide::Controller and pide::OutletController
// (pide/compiled_controller.hpp, tables in flash) and pide::RuntimeController
// (host, tables in vectors) derive from ControllerFrontEnd and differ only in
// where their coefficient tables and rings live, and in step()'s argument
// (M samples, or the outlet sample alone).
//
//     class X : public ControllerFrontEnd<X, Scalar> {
//         friend ControllerFrontEnd<X, Scalar>;
//         const LawTables<Scalar>& law_tables() const;  // or static constexpr: the coefficient tables
//         const LawShape& law_shape() const;      // or static constexpr: the law's shape
//         LawBuffers<Scalar> buffers();           // the rings
//         static constexpr SampleRangeCheck kSampleRangeCheck = ...;
//         ControllerCore<Scalar> core_;           // the step's state, after the rings
//     };
//
// The derived class holds the step's state (ControllerCore: ring heads, the
// last applied input, the status and the fault policy) after its rings, as
// its last member, so that the rings start the object; each function below
// is one call into controller_core.hpp:
//
//     reset()            zero the rings, the counters and the status
//     preload(in, out)   a bumpless start from a known past
//     last_status()      the step's flags and counters
//     fault_policy()     set_fault_policy(p): the safe-state rule
//     last_applied()     U_k, the value step() returned last
//     sensor_count(), tap_count(), outlet_tap_count(), input_tap_count()
#pragma once

#include <cstddef>

#include "pide/controller_core.hpp"
#include "pide/law_tables.hpp"
#include "pide/status.hpp"

namespace pide {

/// Whether the step checks samples against the header's sensor_range: decided
/// at compile time (a header's constant) or read from LawTables::sample_range.
enum class SampleRangeCheck : unsigned char { off, on, from_tables };

template <class Derived, class Scalar>
class ControllerFrontEnd {
public:
    using scalar_type = Scalar;

    /// Zero history, counters and status.
    void reset() noexcept { core().reset(derived().law_tables(), derived().buffers()); }

    /// Bumpless start from a known past (after reset()): input_at_lag(l) = U(t_0 - l T),
    /// l = 1..input_tap_count() (outlet feedback: up to outlet_tap_count() + the outlet jump
    /// lag); outlet_at_lag(l) = u(1, t_0 - l T), raw samples, l = 1..outlet_tap_count() - 1.
    /// past: held (the default) or continuous (no held steps; input_at_lag(0) = U(t_0) is
    /// asked too). The details are ControllerCore::preload's.
    template <class InputAtLag, class OutletAtLag>
    void preload(InputAtLag&& input_at_lag, OutletAtLag&& outlet_at_lag, PastInput past = PastInput::held) noexcept {
        core().preload(derived().law_tables(), derived().buffers(), input_at_lag, outlet_at_lag, past);
    }

    const StepStatus& last_status() const noexcept { return core().last_status(); }
    void set_fault_policy(const FaultPolicy<Scalar>& policy) noexcept { core().set_fault_policy(policy); }
    const FaultPolicy<Scalar>& fault_policy() const noexcept { return core().fault_policy(); }
    Scalar last_applied() const noexcept { return core().last_applied(); }

    /// Samples step() reads: M (the last is the outlet u(1, t_k)), or 1 for outlet feedback.
    std::size_t sensor_count() const noexcept { return derived().law_shape().sensor_count(); }
    /// Taps of the law (spatial + outlet + input), and of the outlet and input histories.
    std::size_t tap_count() const noexcept { return derived().law_shape().tap_count(); }
    std::size_t outlet_tap_count() const noexcept { return derived().law_shape().outlet_tap_count(); }
    std::size_t input_tap_count() const noexcept { return derived().law_shape().input_tap_count(); }

protected:
    ControllerFrontEnd() = default;

    /// One period: samples[j] = u(y_j, t_k), sensor_count() of them. Returns U_k.
    Scalar step_samples(const Scalar* samples) noexcept {
        Derived& d = derived();
        if constexpr (Derived::kSampleRangeCheck == SampleRangeCheck::from_tables) {
            const LawTables<Scalar>& t = d.law_tables();
            return t.sample_range.enabled ? core().template step<true>(t, d.buffers(), samples)
                                          : core().template step<false>(t, d.buffers(), samples);
        } else {
            return core().template step<Derived::kSampleRangeCheck == SampleRangeCheck::on>(d.law_tables(), d.buffers(),
                                                                                            samples);
        }
    }

private:
    Derived& derived() noexcept { return static_cast<Derived&>(*this); }
    const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }
    ControllerCore<Scalar>& core() noexcept { return derived().core_; }
    const ControllerCore<Scalar>& core() const noexcept { return derived().core_; }
};

}  // namespace pide
