// pide/compiled_controller.hpp - the fixed-size storage of a controller for one
// generated gains header, either feedback kind (C++17, no allocation): the
// base of pide::Controller (state feedback) and pide::OutletController (outlet
// feedback), which add only their step() and the checks of their kind.
//
// Every coefficient of the discrete law (law_coefficients.hpp) is a static
// constexpr array computed at compile time from the header's tables (flash on
// the target), each zero-padded to a multiple of 8 entries. The object holds
// only the histories, each with a 7-word mirror (history_ring.hpp), and the
// step's few words of state (controller_front_end.hpp) (RAM):
//
//     sensor_history_ [L_s (M-1) + 7]   outlet_history_ [L_o + 7]   input_history_ [L_i - 1 + 7]
//     jump_history_ [J + 7] (hold_midpoint, else 1)    exponential sum states    core
//
// Outlet feedback has no sensor rows (the sensor ring is its 7 mirror words).
// With history_sums = exponential the outlet and input rings are summed by the
// block recursion of exponential_history.hpp, its tables decoded at compile
// time (compiled_history_sums.hpp) and its state beside the rings; the outlet
// and input coefficient arrays are then read only by that decoding, so they
// are not in flash.
//
// A header that breaks a rule of the contract (pide::check_gains), or whose
// spatial grid exceeds kMaxCompileTimeSpatialNodes, is built as a small valid
// placeholder law with zero coefficients, so that the derived class's
// static_assert is what the compiler reports.
#pragma once

#include <array>
#include <cstddef>

#include "pide/compiled_history_sums.hpp"
#include "pide/controller_front_end.hpp"
#include "pide/gains_format.hpp"
#include "pide/gains_header.hpp"
#include "pide/law_coefficients.hpp"
#include "pide/layout.hpp"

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

/// The contract's verdict on the header; not evaluated beyond the compile-time budget
/// (a static_assert of pide::Controller reports that).
template <class Gains>
constexpr GainsCheck compile_time_contract() {
    return within_compile_time_budget<Gains>() ? check_header<Gains>() : GainsCheck{};
}

template <class Gains>
constexpr bool header_usable() {
    return within_compile_time_budget<Gains>() && check_header<Gains>().ok();
}

/// The header's settings when it is usable, else those of a small valid law of its kind.
template <class Gains>
constexpr GainsSettings usable_settings() {
    if constexpr (header_usable<Gains>()) return header_settings<Gains>();
    GainsSettings placeholder;
    placeholder.input_delay_s = placeholder.state_delay_s = placeholder.period_s = 1.0;
    if (header_settings<Gains>().feedback == Feedback::outlet) {
        placeholder.feedback = Feedback::outlet;
        placeholder.sensor_count = 1;
        placeholder.outlet_filter_count = 1;
        placeholder.input_filter_count = 2;
    } else {
        placeholder.sensor_count = 2;
    }
    return placeholder;
}

/// Which coefficient table header_coefficients() builds.
enum class LawPart : unsigned char { spatial, outlet, input, jump };

/// One coefficient table of the header's law, N entries (zeros for an unusable header).
template <class Gains, class Scalar, LawPart part, std::size_t N>
constexpr std::array<Scalar, N> header_coefficients() {
    std::array<Scalar, N> out{};
    if constexpr (header_usable<Gains>()) {
        LawCoefficientBuffers<Scalar> to;
        if constexpr (part == LawPart::spatial) to.spatial = out.data();
        if constexpr (part == LawPart::outlet) to.outlet = out.data();
        if constexpr (part == LawPart::input) to.input = out.data();
        if constexpr (part == LawPart::jump) to.jump = out.data();
        const GainsSettings s = header_settings<Gains>();
        build_law_coefficients(s, law_shape(s), HeaderTables<Gains>::kPointers, to);
    }
    return out;
}

template <class Gains, class Scalar>
constexpr Scalar header_implicit_gain() {
    if constexpr (header_usable<Gains>()) {
        const GainsSettings s = header_settings<Gains>();
        return implicit_gain<Scalar>(s, law_shape(s), HeaderTables<Gains>::kPointers);
    }
    return Scalar(1);
}

/// The exponential-sum tables of one ring (kEncoded: the header's encoded table), decoded at
/// compile time; none with direct sums.
template <class Gains, class Scalar, const auto& kEncoded, std::size_t kTaps, const auto& kCoefficients>
struct CompiledRingSums {
    static constexpr bool kEnabled =
        header_usable<Gains>() && header_settings<Gains>().history_sums == HistorySums::exponential;
    static constexpr EncodedHistoryCounts kCounts =
        kEnabled ? encoded_history_counts(kEncoded.data(), kEncoded.size(), kTaps) : EncodedHistoryCounts{};
    static constexpr auto kStorage =
        compile_history_sums<Scalar, kCounts.segments, kCounts.real_modes, kCounts.pair_modes, kCounts.direct_blocks>(
            kEncoded, kCounts, kCoefficients.data());
    static constexpr ExponentialTables<Scalar> kTables = history_sum_tables(kStorage, kCounts);
    using State = HistorySumState<Scalar, kCounts.state_words, kCounts.segments>;
};

}  // namespace detail

template <class Gains, class Scalar>
class CompiledController : public ControllerFrontEnd<CompiledController<Gains, Scalar>, Scalar> {
    friend ControllerFrontEnd<CompiledController<Gains, Scalar>, Scalar>;

public:
    static constexpr GainsSettings kSettings = detail::header_settings<Gains>();
    static constexpr LawShape kShape = pide::law_shape(detail::usable_settings<Gains>());
    static constexpr SampleRangeCheck kSampleRangeCheck =
        kSettings.sensor_range_enabled ? SampleRangeCheck::on : SampleRangeCheck::off;
    /// Samples step() reads (M; 1 for outlet feedback).
    static constexpr std::size_t kSensorCount = kShape.sensor_count();
    static constexpr std::size_t kSpatialTapCount = kShape.spatial_tap_count();
    static constexpr std::size_t kOutletTapCount = kShape.outlet_tap_count();  ///< L_o (outlet feedback: L_y)
    static constexpr std::size_t kInputTapCount = kShape.input_tap_count();    ///< L_i - 1 (outlet feedback: L_u - 1)
    /// Half jumps of the held input kept for hold_midpoint (jump_history.hpp), 0 without it.
    static constexpr std::size_t kJumpSlots = kShape.jump_slots;
    /// Taps of the law, and the history words it needs.
    static constexpr std::size_t kTapCount = kShape.tap_count();
    /// Words the rings store (histories plus mirrors), and multiply-adds per step
    /// (each ring's taps rounded up to whole blocks of 8).
    static constexpr std::size_t kHistoryStorageWords =
        ring_storage_words(kSpatialTapCount) + ring_storage_words(kOutletTapCount) +
        ring_storage_words(kInputTapCount) + (kJumpSlots > 0 ? ring_storage_words(kJumpSlots) : 0);
    static constexpr std::size_t kMultiplyAddCount = ring_coefficient_words(kSpatialTapCount) +
                                                     ring_coefficient_words(kOutletTapCount) +
                                                     ring_coefficient_words(kInputTapCount);

    static constexpr std::array<Scalar, ring_coefficient_words(kSpatialTapCount)> kSpatialCoefficients =
        detail::header_coefficients<Gains, Scalar, detail::LawPart::spatial,
                                    ring_coefficient_words(kSpatialTapCount)>();
    static constexpr std::array<Scalar, ring_coefficient_words(kOutletTapCount)> kOutletCoefficients =
        detail::header_coefficients<Gains, Scalar, detail::LawPart::outlet, ring_coefficient_words(kOutletTapCount)>();
    static constexpr std::array<Scalar, ring_coefficient_words(kInputTapCount)> kInputCoefficients =
        detail::header_coefficients<Gains, Scalar, detail::LawPart::input, ring_coefficient_words(kInputTapCount)>();
    /// The jump correction's weights (hold_midpoint; one placeholder entry without it).
    static constexpr std::size_t kJumpCoefficientWords = kShape.jump_correction_length() > 0
                                                             ? kShape.jump_correction_length()
                                                             : 1;
    static constexpr std::array<Scalar, kJumpCoefficientWords> kJumpCoefficients =
        detail::header_coefficients<Gains, Scalar, detail::LawPart::jump, kJumpCoefficientWords>();
    static constexpr Scalar kImplicitGain = detail::header_implicit_gain<Gains, Scalar>();

    using OutletSums =
        detail::CompiledRingSums<Gains, Scalar, Gains::outlet_history_sums, kOutletTapCount, kOutletCoefficients>;
    using InputSums =
        detail::CompiledRingSums<Gains, Scalar, Gains::input_history_sums, kInputTapCount, kInputCoefficients>;
    /// history_sums = exponential: the outlet and input sums by the block recursion.
    static constexpr bool kExponentialSums = OutletSums::kEnabled;
    /// Flash bytes of the tables step() reads: the spatial and jump weights (where the law has
    /// them), and the outlet and input coefficients or, with exponential sums, their tables.
    static constexpr std::size_t kTableBytes =
        (kSpatialTapCount > 0 ? sizeof(kSpatialCoefficients) : 0) +
        (kShape.jump_correction_length() > 0 ? sizeof(kJumpCoefficients) : 0) +
        (kExponentialSums ? sizeof(OutletSums::kStorage) + sizeof(InputSums::kStorage)
                          : sizeof(kOutletCoefficients) + sizeof(kInputCoefficients));

private:
    static constexpr LawTables<Scalar> tables_of_header() noexcept {
        LawCoefficients<Scalar> c;
        c.spatial = kSpatialCoefficients.data();
        c.jump = kJumpCoefficients.data();
        c.implicit_gain = kImplicitGain;
        if constexpr (kExponentialSums) {
            c.outlet_sums = &OutletSums::kTables;
            c.input_sums = &InputSums::kTables;
        } else {
            c.outlet = kOutletCoefficients.data();
            c.input = kInputCoefficients.data();
        }
        return make_law_tables(detail::usable_settings<Gains>(), kShape, c);
    }

public:
    /// The coefficient tables the step reads (zero-padded, history_ring.hpp), for inspection.
    static constexpr LawTables<Scalar> kLawTables = tables_of_header();
    static constexpr const LawTables<Scalar>& law_tables() noexcept { return kLawTables; }
    static constexpr const LawShape& law_shape() noexcept { return kShape; }

protected:
    CompiledController() noexcept { this->reset(); }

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
    typename OutletSums::State outlet_sum_state_{};
    typename InputSums::State input_sum_state_{};
    ControllerCore<Scalar> core_{};
};

}  // namespace pide
