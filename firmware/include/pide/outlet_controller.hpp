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
//     z_k = y_k - (U_{k-M} - U_{k-M-1}) / 2,      M = outlet_jump_lag = (1 + D1)/T
//     U_k (1 - k_u[0]) = sum_{l<L_y} k_y[l] z_{k-l} + sum_{1<=l<L_u} k_u[l] U_{k-l}
//
// z_k is the outlet sample with half the held input's jump that reaches the
// outlet at t_k taken out (the mean of its two sides): in these coordinates the
// input filter spans 2 + D1 (+ T) instead of 2 + D1 + D2. It is the
// state-feedback step of controller_core.hpp with no sensor rows: the outlet
// ring holds z (k_y), formed from the held sample and the input ring, which
// holds the applied U (k_u[1..], lags 1..L_u-1 >= M + 1), so the fault
// handling (a bad y holds the last good one and never enters the history;
// safe_output after max_bad_outlet_steps), the output filter, the saturation,
// reset(), preload() and the status are the same code. Both coefficient
// tables are static constexpr arrays (flash), zero-padded to blocks of 8; the
// object holds the rings and the step's state (RAM):
//
//     outlet_history_ [L_y + 7]   input_history_ [L_u - 1 + 7]   empty sensor ring [7]   core_
//
// A header that breaks the contract, or one for state feedback, fails to
// compile with a static_assert naming the rule.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include "pide/compiled_history_sums.hpp"
#include "pide/controller_core.hpp"
#include "pide/gains_format.hpp"
#include "pide/gains_header.hpp"
#include "pide/history_ring.hpp"
#include "pide/status.hpp"

namespace pide {

namespace detail {

template <class Gains>
constexpr bool outlet_header_usable() {
    return header_settings<Gains>().feedback == Feedback::outlet && check_header<Gains>().ok();
}

template <class Gains>
constexpr LawShape outlet_law_shape() {
    if constexpr (outlet_header_usable<Gains>()) return law_shape(header_settings<Gains>());
    GainsSettings placeholder;
    placeholder.input_delay_s = placeholder.state_delay_s = placeholder.period_s = 1.0;
    placeholder.sensor_count = 1;
    placeholder.feedback = Feedback::outlet;
    placeholder.outlet_filter_length = 1;
    placeholder.input_filter_length = 2;
    return law_shape(placeholder);
}

/// out[l - first] = table[l] for l = first..first+count-1, the rest of out 0.
template <class Scalar, std::size_t N, class Table>
constexpr std::array<Scalar, N> filter_coefficients_of(const Table& table, std::size_t first, std::size_t count,
                                                       bool usable) {
    std::array<Scalar, N> out{};
    if (usable)
        for (std::size_t l = 0; l < count; ++l) out[l] = static_cast<Scalar>(table[first + l]);
    return out;
}

}  // namespace detail

template <class Gains, class Scalar = detail::table_scalar_t<Gains>>
class OutletController {
    static constexpr GainsCheck kContract = detail::check_header<Gains>();
    static_assert(detail::header_obeys_contract<kContract.rule, kContract.table>());
    static_assert(!kContract.ok() || detail::header_settings<Gains>().feedback == Feedback::outlet,
                  "pide::OutletController: the gains header is for state feedback (feedback = state): "
                  "use pide::Controller (pide/controller.hpp)");
    static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                  "pide::OutletController: Scalar must be float or double");
    static constexpr bool kUsable = detail::outlet_header_usable<Gains>();

public:
    using scalar_type = Scalar;
    static constexpr GainsSettings kSettings = detail::header_settings<Gains>();
    static constexpr LawShape kShape = detail::outlet_law_shape<Gains>();
    static constexpr std::size_t kOutletTapCount = kShape.outlet_tap_count();  ///< L_y
    static constexpr std::size_t kInputTapCount = kShape.input_tap_count();    ///< L_u - 1
    static constexpr std::size_t kTapCount = kShape.tap_count();
    static constexpr std::size_t kHistoryStorageWords =
        ring_storage_words(0) + ring_storage_words(kOutletTapCount) + ring_storage_words(kInputTapCount);
    static constexpr std::size_t kMultiplyAddCount =
        ring_coefficient_words(kOutletTapCount) + ring_coefficient_words(kInputTapCount);

    static constexpr std::array<Scalar, ring_coefficient_words(kOutletTapCount)> kOutletCoefficients =
        detail::filter_coefficients_of<Scalar, ring_coefficient_words(kOutletTapCount)>(Gains::k_y, 0, kOutletTapCount,
                                                                                        kUsable);
    static constexpr std::array<Scalar, ring_coefficient_words(kInputTapCount)> kInputCoefficients =
        detail::filter_coefficients_of<Scalar, ring_coefficient_words(kInputTapCount)>(Gains::k_u, 1, kInputTapCount,
                                                                                       kUsable);
    /// M: the outlet ring holds y_k - (U_{k-M} - U_{k-M-1})/2.
    static constexpr std::size_t kOutletJumpLag = kUsable ? kSettings.outlet_jump_lag : 0;
    static constexpr Scalar kImplicitGain =
        static_cast<Scalar>(kUsable ? 1.0 / (1.0 - static_cast<double>(Gains::k_u[0])) : 1.0);
    static constexpr OutputStage<Scalar> kOutputStage = make_output_stage<Scalar>(kSettings);

    /// history_sums = exponential: the k_y and k_u sums by the block recursion (compiled_history_sums.hpp).
    static constexpr bool kExponentialSums = kUsable && kSettings.history_sums == HistorySums::exponential;
    static constexpr EncodedHistoryCounts kOutletSumCounts =
        kExponentialSums ? encoded_history_counts(Gains::outlet_history_sums.data(), Gains::outlet_history_sums.size(),
                                                  kOutletTapCount)
                         : EncodedHistoryCounts{};
    static constexpr EncodedHistoryCounts kInputSumCounts =
        kExponentialSums
            ? encoded_history_counts(Gains::input_history_sums.data(), Gains::input_history_sums.size(), kInputTapCount)
            : EncodedHistoryCounts{};
    static constexpr auto kOutletSumTables =
        compile_history_sums<Scalar, kOutletSumCounts.segments, kOutletSumCounts.real_modes,
                             kOutletSumCounts.pair_modes, kOutletSumCounts.direct>(
            Gains::outlet_history_sums, kOutletSumCounts, kOutletCoefficients.data());
    static constexpr auto kInputSumTables =
        compile_history_sums<Scalar, kInputSumCounts.segments, kInputSumCounts.real_modes, kInputSumCounts.pair_modes,
                             kInputSumCounts.direct>(Gains::input_history_sums, kInputSumCounts,
                                                     kInputCoefficients.data());
    static constexpr ExponentialTables<Scalar> kOutletSums = history_sum_tables(kOutletSumTables, kOutletSumCounts);
    static constexpr ExponentialTables<Scalar> kInputSums = history_sum_tables(kInputSumTables, kInputSumCounts);

    OutletController() noexcept { reset(); }

    /// y = u(1, t_k). Returns the input to apply for the next period.
    Scalar step(Scalar outlet_sample) noexcept {
        return core_.template step<kSettings.sensor_range_enabled>(law_tables(), buffers(), &outlet_sample);
    }

    /// Zero history, counters and status.
    void reset() noexcept { core_.reset(law_tables(), buffers()); }

    /// Bumpless start from a known past (after reset()): input_at_lag(l) = U(t_0 - l T),
    /// l = 1..kOutletTapCount + kOutletJumpLag (below); outlet_at_lag(l) = y(t_0 - l T), raw samples,
    /// l = 1..kOutletTapCount-1. The outlet ring gets z at lag l from y(t_0 - l T) and the
    /// input at lags l + M and l + M + 1, so input_at_lag is also called past the input
    /// ring, up to lag kOutletTapCount + M. Lags whose past is unknown may be given as 0:
    /// the past is then taken as that input (an unknown stretch of zeros has no jumps), as
    /// the observer the filters stand for would take it. past: held (the default) or continuous
    /// (no held steps; input_at_lag(0) = U(t_0) is asked too): ControllerCore::preload.
    template <class InputAtLag, class OutletAtLag>
    void preload(InputAtLag&& input_at_lag, OutletAtLag&& outlet_at_lag, PastInput past = PastInput::held) noexcept {
        core_.preload(law_tables(), buffers(), input_at_lag, outlet_at_lag, past);
    }

    const StepStatus& last_status() const noexcept { return core_.last_status(); }
    void set_fault_policy(const FaultPolicy<Scalar>& policy) noexcept { core_.set_fault_policy(policy); }
    const FaultPolicy<Scalar>& fault_policy() const noexcept { return core_.fault_policy(); }
    Scalar last_applied() const noexcept { return core_.last_applied(); }

    /// The coefficient tables the step reads (zero-padded, history_ring.hpp), for inspection.
    static constexpr LawTables<Scalar> law_tables() noexcept {
        if constexpr (kExponentialSums) {
            LawTables<Scalar> t =
                make_law_tables<Scalar>(kShape, kNoSensorCoefficients.data(), nullptr, nullptr, kImplicitGain,
                                        kOutputStage, make_sample_range<Scalar>(kSettings), kOutletJumpLag);
            t.outlet_sums = &kOutletSums;
            t.input_sums = &kInputSums;
            return t;
        } else {
            return make_law_tables(kShape, kNoSensorCoefficients.data(), kOutletCoefficients.data(),
                                   kInputCoefficients.data(), kImplicitGain, kOutputStage,
                                   make_sample_range<Scalar>(kSettings), kOutletJumpLag);
        }
    }

private:
    static constexpr std::array<Scalar, 1> kNoSensorCoefficients{};

    LawBuffers<Scalar> buffers() noexcept {
        return LawBuffers<Scalar>{no_sensor_history_.data(),   outlet_history_.data(),
                                  input_history_.data(),       nullptr,
                                  outlet_sum_state_.buffers(), input_sum_state_.buffers()};
    }

    std::array<Scalar, ring_storage_words(0)> no_sensor_history_{};
    std::array<Scalar, ring_storage_words(kOutletTapCount)> outlet_history_{};
    std::array<Scalar, ring_storage_words(kInputTapCount)> input_history_{};
    HistorySumState<Scalar, kOutletSumCounts.state_words, kOutletSumCounts.segments> outlet_sum_state_{};
    HistorySumState<Scalar, kInputSumCounts.state_words, kInputSumCounts.segments> input_sum_state_{};
    ControllerCore<Scalar> core_{};
};

}  // namespace pide
