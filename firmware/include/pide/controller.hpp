// pide/controller.hpp - the fixed-size controller for one generated gains header.
//
//     pide::Controller<pide_case_i::Gains> controller;     // Scalar = the tables' type
//     float u = controller.step(samples);                   // samples[M]: u(y_j, t_k), last = u(1, t_k)
//
// All coefficients of the discrete law (law_tables.hpp: quadrature weights x
// kernel values, end corrections, reconstruction FIR weights and history
// interpolation, plus the header's source-term correction tables) are static
// constexpr arrays computed at compile time from the header's tables (flash
// on the target), each zero-padded to a multiple of 8 entries. The object
// holds only the histories, each with a 7-word mirror (history_ring.hpp),
// and a few words of state (RAM):
//
//     sensor_history_ [L_s (M-1) + 7]   outlet_history_ [L_o + 7]   input_history_ [L_i - 1 + 7]   core_
//
// With history_sums = exponential the outlet and input rings are summed by the
// block recursion of exponential_history.hpp (its tables decoded at compile
// time, compiled_history_sums.hpp, and its state beside the rings).
//
// A header that breaks a rule of the contract (pide::check_gains in
// gains_format.hpp), or whose spatial grid exceeds kMaxCompileTimeSpatialNodes,
// fails to compile with a static_assert; the instantiation it reports names
// the rule (pide::GainsRule) and the table.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include "pide/compiled_history_sums.hpp"
#include "pide/controller_core.hpp"
#include "pide/gains_format.hpp"
#include "pide/gains_header.hpp"
#include "pide/law_tables.hpp"
#include "pide/layout.hpp"
#include "pide/status.hpp"

namespace pide {

/// Spatial intervals (M-1)R whose coefficients pide::Controller builds at
/// compile time: 10^5 (M = 1001, T = 1e-5 s) stays under GCC's default
/// -fconstexpr-ops-limit (2^25), about 300 operations per fine node.
inline constexpr std::size_t kMaxCompileTimeSpatialNodes = 100000;

namespace detail {

template <class Gains>
constexpr bool within_compile_time_budget() {
    return Gains::sensor_count < 2 ||
           (Gains::sensor_count - 1) * Gains::reconstruction_factor <= kMaxCompileTimeSpatialNodes;
}

template <class Gains>
constexpr GainsCheck check_state_header() {
    return within_compile_time_budget<Gains>() ? check_header<Gains>() : GainsCheck{};
}

/// The header can be built into a state-feedback controller: within the
/// compile-time budget (the contract's check is not run beyond it; a
/// static_assert reports it), of the state kind, and obeying the contract.
template <class Gains>
constexpr bool header_usable() {
    return within_compile_time_budget<Gains>() && header_settings<Gains>().feedback == Feedback::state &&
           check_header<Gains>().ok();
}

/// The law's shape of a usable header, else a small valid one (so that a
/// broken header reports its static_assert, not errors of arrays it sizes).
template <class Gains>
constexpr LawShape state_law_shape() {
    if constexpr (header_usable<Gains>()) return law_shape(header_settings<Gains>());
    GainsSettings placeholder;
    placeholder.input_delay_s = placeholder.state_delay_s = placeholder.period_s = 1.0;
    placeholder.sensor_count = 2;
    return law_shape(placeholder);
}

/// Coefficient builders; a header that breaks the contract or the budget gets zeros (a static_assert reports it).
template <class Gains, class Scalar, std::size_t N>
constexpr std::array<Scalar, N> spatial_coefficients_of() {
    std::array<Scalar, N> out{};
    if constexpr (header_usable<Gains>())
        build_spatial_coefficients(law_shape(header_settings<Gains>()), Gains::j1.data(), out.data(),
                                   Gains::spatial_correction.data());
    return out;
}

template <class Gains, class Scalar, std::size_t N>
constexpr std::array<Scalar, N> outlet_coefficients_of() {
    std::array<Scalar, N> out{};
    if constexpr (header_usable<Gains>())
        build_outlet_coefficients(law_shape(header_settings<Gains>()), Gains::g1.data(), Gains::j1.data(), out.data(),
                                  Gains::outlet_correction.data());
    return out;
}

template <class Gains, class Scalar, std::size_t N>
constexpr std::array<Scalar, N> input_coefficients_of() {
    std::array<Scalar, N> out{};
    if constexpr (header_usable<Gains>())
        build_input_coefficients(law_shape(header_settings<Gains>()), Gains::j0.data(), out.data());
    return out;
}

template <class Gains, class Scalar, std::size_t N>
constexpr std::array<Scalar, N> jump_coefficients_of() {
    std::array<Scalar, N> out{};
    if constexpr (header_usable<Gains>())
        for (std::size_t m = 0; m < Gains::jump_correction.size() && m < N; ++m)
            out[m] = static_cast<Scalar>(Gains::jump_correction[m]);
    return out;
}

template <class Gains>
constexpr double implicit_factor_of() {
    if constexpr (header_usable<Gains>())
        return implicit_input_factor(law_shape(header_settings<Gains>()), Gains::j0.data());
    return 1.0;
}

}  // namespace detail

template <class Gains, class Scalar = detail::table_scalar_t<Gains>>
class Controller {
    static constexpr GainsCheck kContract = detail::check_state_header<Gains>();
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
    using scalar_type = Scalar;
    static constexpr GainsSettings kSettings = detail::header_settings<Gains>();
    static constexpr LawShape kShape = detail::state_law_shape<Gains>();
    static constexpr std::size_t kSensorCount = Gains::sensor_count;
    static constexpr std::size_t kSpatialTapCount = kShape.spatial_tap_count();
    static constexpr std::size_t kOutletTapCount = kShape.outlet_tap_count();
    static constexpr std::size_t kInputTapCount = kShape.input_tap_count();
    /// Half jumps of the held input kept for hold_midpoint (jump_history.hpp), 0 without it.
    static constexpr std::size_t kJumpSlots = kShape.jump_slots;
    /// Taps of the law, and the history words it needs.
    static constexpr std::size_t kTapCount = kShape.tap_count();
    /// Words the rings store (histories plus three mirrors), and multiply-adds per step
    /// (each ring's taps rounded up to whole blocks of 8).
    static constexpr std::size_t kHistoryStorageWords =
        ring_storage_words(kSpatialTapCount) + ring_storage_words(kOutletTapCount) +
        ring_storage_words(kInputTapCount) + (kJumpSlots > 0 ? ring_storage_words(kJumpSlots) : 0);
    static constexpr std::size_t kMultiplyAddCount = ring_coefficient_words(kSpatialTapCount) +
                                                     ring_coefficient_words(kOutletTapCount) +
                                                     ring_coefficient_words(kInputTapCount);

    static constexpr std::array<Scalar, ring_coefficient_words(kSpatialTapCount)> kSpatialCoefficients =
        detail::spatial_coefficients_of<Gains, Scalar, ring_coefficient_words(kSpatialTapCount)>();
    static constexpr std::array<Scalar, ring_coefficient_words(kOutletTapCount)> kOutletCoefficients =
        detail::outlet_coefficients_of<Gains, Scalar, ring_coefficient_words(kOutletTapCount)>();
    static constexpr std::array<Scalar, ring_coefficient_words(kInputTapCount)> kInputCoefficients =
        detail::input_coefficients_of<Gains, Scalar, ring_coefficient_words(kInputTapCount)>();
    static constexpr Scalar kImplicitGain = static_cast<Scalar>(1.0 / detail::implicit_factor_of<Gains>());
    /// The jump correction's weights (hold_midpoint; one placeholder entry without it).
    static constexpr std::size_t kJumpCoefficientWords = kShape.jump_correction_length() > 0
                                                             ? kShape.jump_correction_length()
                                                             : 1;
    static constexpr std::array<Scalar, kJumpCoefficientWords> kJumpCoefficients =
        detail::jump_coefficients_of<Gains, Scalar, kJumpCoefficientWords>();
    static constexpr OutputStage<Scalar> kOutputStage = make_output_stage<Scalar>(kSettings);

    /// history_sums = exponential: the outlet and input sums by the block recursion
    /// (compiled_history_sums.hpp); the two coefficient tables above are then not in flash.
    static constexpr bool kExponentialSums =
        detail::header_usable<Gains>() && kSettings.history_sums == HistorySums::exponential;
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

    Controller() noexcept { reset(); }

    /// samples[j] = u(y_j, t_k), j = 0..sensor_count-1 (the last is the outlet u(1, t_k)).
    /// Returns the input to apply for the next period.
    Scalar step(const Scalar* samples) noexcept {
        return core_.template step<kSettings.sensor_range_enabled>(law_tables(), buffers(), samples);
    }
    Scalar step(const std::array<Scalar, kSensorCount>& samples) noexcept { return step(samples.data()); }

    /// Zero history, counters and status.
    void reset() noexcept { core_.reset(law_tables(), buffers()); }

    /// Bumpless start from a known past (after reset()): input_at_lag(l) = U(t_0 - l T),
    /// l = 1..kInputTapCount; outlet_at_lag(l) = u(1, t_0 - l T), l = 1..kOutletTapCount-1.
    /// past: held (the default) or continuous (no held steps; input_at_lag(0) = U(t_0) is asked
    /// too): ControllerCore::preload.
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
                make_law_tables<Scalar>(kShape, kSpatialCoefficients.data(), nullptr, nullptr, kImplicitGain,
                                        kOutputStage, make_sample_range<Scalar>(kSettings));
            t.jump_coefficients = kJumpCoefficients.data();
            t.outlet_sums = &kOutletSums;
            t.input_sums = &kInputSums;
            return t;
        } else {
            LawTables<Scalar> t = make_law_tables(kShape, kSpatialCoefficients.data(), kOutletCoefficients.data(),
                                                  kInputCoefficients.data(), kImplicitGain, kOutputStage,
                                                  make_sample_range<Scalar>(kSettings));
            t.jump_coefficients = kJumpCoefficients.data();
            return t;
        }
    }

private:
    LawBuffers<Scalar> buffers() noexcept {
        return LawBuffers<Scalar>{sensor_history_.data(),      outlet_history_.data(),
                                  input_history_.data(),       kJumpSlots > 0 ? jump_history_.data() : nullptr,
                                  outlet_sum_state_.buffers(), input_sum_state_.buffers()};
    }

    std::array<Scalar, ring_storage_words(kSpatialTapCount)> sensor_history_{};
    std::array<Scalar, ring_storage_words(kOutletTapCount)> outlet_history_{};
    std::array<Scalar, ring_storage_words(kInputTapCount)> input_history_{};
    std::array<Scalar, (kJumpSlots > 0 ? ring_storage_words(kJumpSlots) : 1)> jump_history_{};
    HistorySumState<Scalar, kOutletSumCounts.state_words, kOutletSumCounts.segments> outlet_sum_state_{};
    HistorySumState<Scalar, kInputSumCounts.state_words, kInputSumCounts.segments> input_sum_state_{};
    ControllerCore<Scalar> core_{};
};

}  // namespace pide
