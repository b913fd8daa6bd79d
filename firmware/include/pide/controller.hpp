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
//     sensor_rows_ [L_s (M-1) + 7]   outlet_ [L_o + 7]   input_ [L_i - 1 + 7]   core_ (heads, status)
//
// A header whose format version, sizes or constants do not match, whose
// 1 - c_0 is 0, or whose spatial grid exceeds kMaxCompileTimeSpatialNodes fails
// to compile with a static_assert naming the problem.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include "pide/controller_core.hpp"
#include "pide/gains_format.hpp"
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
constexpr LawShape gains_law_shape() {
    return make_law_shape(Gains::quadrature, Gains::sensor_count, Gains::reconstruction_factor, Gains::period_s,
                          Gains::input_delay_s, Gains::state_delay_s, Gains::source_correction);
}

template <class Gains, class Scalar, std::size_t N>
constexpr std::array<Scalar, N> gains_spatial_coefficients() {
    std::array<Scalar, N> out{};
    build_spatial_coefficients(gains_law_shape<Gains>(), Gains::j1.data(), out.data(),
                               Gains::spatial_correction.data());
    return out;
}

template <class Gains, class Scalar, std::size_t N>
constexpr std::array<Scalar, N> gains_outlet_coefficients() {
    std::array<Scalar, N> out{};
    build_outlet_coefficients(gains_law_shape<Gains>(), Gains::g1.data(), Gains::j1.data(), out.data(),
                              Gains::outlet_correction.data());
    return out;
}

template <class Gains, class Scalar, std::size_t N>
constexpr std::array<Scalar, N> gains_input_coefficients() {
    std::array<Scalar, N> out{};
    build_input_coefficients(gains_law_shape<Gains>(), Gains::j0.data(), out.data());
    return out;
}

template <class Gains>
using table_scalar_t = std::remove_cv_t<typename std::remove_reference_t<decltype(Gains::j1)>::value_type>;

}  // namespace detail

template <class Gains, class Scalar = detail::table_scalar_t<Gains>>
class Controller {
    static_assert(Gains::format_version == kGainsFormatVersion,
                  "pide::Controller: the gains header's format_version does not match "
                  "pide::kGainsFormatVersion; regenerate it with the matching gains_gen");
    static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                  "pide::Controller: Scalar must be float or double");
    static_assert(Gains::sensor_count >= 2, "pide::Controller: sensor_count must be at least 2");
    static_assert(Gains::period_s > 0.0 && Gains::input_delay_s > 0.0 && Gains::state_delay_s > 0.0,
                  "pide::Controller: period_s, input_delay_s and state_delay_s must be positive");
    static_assert(Gains::reconstruction_factor >= 1, "pide::Controller: reconstruction_factor must be >= 1");
    static_assert(Gains::spatial_node_count ==
                      layout::spatial_node_count(Gains::sensor_count, Gains::reconstruction_factor),
                  "pide::Controller: spatial_node_count != (sensor_count - 1) * reconstruction_factor + 1");
    static_assert(Gains::j1.size() == Gains::spatial_node_count,
                  "pide::Controller: table j1 must have spatial_node_count entries");
    static_assert(Gains::outlet_lag_count == layout::delay_grid(Gains::state_delay_s, Gains::period_s).node_count,
                  "pide::Controller: outlet_lag_count does not match layout::delay_grid(state_delay_s, period_s)");
    static_assert(Gains::input_lag_count == layout::delay_grid(Gains::input_delay_s, Gains::period_s).node_count,
                  "pide::Controller: input_lag_count does not match layout::delay_grid(input_delay_s, period_s)");
    static_assert(Gains::g1.size() == Gains::outlet_lag_count,
                  "pide::Controller: table g1 must have outlet_lag_count entries");
    static_assert(Gains::j0.size() == Gains::input_lag_count,
                  "pide::Controller: table j0 must have input_lag_count entries");
    static_assert(!Gains::source_correction || Gains::reconstruction_factor > 1,
                  "pide::Controller: source_correction requires reconstruction_factor > 1");
    static_assert(Gains::spatial_correction.size() == Gains::spatial_correction_count &&
                      Gains::spatial_correction_count == detail::gains_law_shape<Gains>().spatial_correction_size(),
                  "pide::Controller: spatial_correction must have history_rows * (sensor_count - 1) entries "
                  "(0 without source_correction)");
    static_assert(Gains::outlet_correction.size() == Gains::outlet_correction_count &&
                      Gains::outlet_correction_count == detail::gains_law_shape<Gains>().outlet_correction_length,
                  "pide::Controller: outlet_correction_count does not match "
                  "source_correction_outlet_length (0 without source_correction)");
    static_assert(detail::gains_law_shape<Gains>().input_size() >= 1,
                  "pide::Controller: input_delay_s is below 1e-9 period_s: the input history has no lag "
                  "(the law needs at least one past input)");
    static_assert(Gains::output_filter_tau_s >= 0.0, "pide::Controller: output_filter_tau_s must be >= 0");
    static_assert(!Gains::saturation_enabled || Gains::saturation_lo <= Gains::saturation_hi,
                  "pide::Controller: saturation_lo must not exceed saturation_hi");

    static_assert((Gains::sensor_count - 1) * Gains::reconstruction_factor <= kMaxCompileTimeSpatialNodes,
                  "pide::Controller: more than pide::kMaxCompileTimeSpatialNodes spatial intervals "
                  "(sensor_count - 1) * reconstruction_factor: the compile-time coefficient build would "
                  "exceed the compiler's constexpr operation limit; use fewer sensors or a longer period, "
                  "or pide::RuntimeController");

public:
    using scalar_type = Scalar;
    static constexpr LawShape kShape = detail::gains_law_shape<Gains>();
    static constexpr std::size_t sensor_count = Gains::sensor_count;
    static constexpr std::size_t kSpatialSize = kShape.spatial_size();
    static constexpr std::size_t kOutletSize = kShape.outlet_size();
    static constexpr std::size_t kInputSize = kShape.input_size();
    /// Taps of the law, and the history words it needs.
    static constexpr std::size_t kTapCount = kShape.tap_count();
    static constexpr std::size_t kHistoryWords = kTapCount;
    /// Words the rings store (histories plus three mirrors), and multiply-adds per step
    /// (each ring's taps rounded up to whole blocks of 8).
    static constexpr std::size_t kHistoryStorageWords =
        ring_storage_words(kSpatialSize) + ring_storage_words(kOutletSize) + ring_storage_words(kInputSize);
    static constexpr std::size_t kMultiplyAddCount = ring_coefficient_words(kSpatialSize) +
                                                     ring_coefficient_words(kOutletSize) +
                                                     ring_coefficient_words(kInputSize);

    static constexpr std::array<Scalar, ring_coefficient_words(kSpatialSize)> kSpatialCoefficients =
        detail::gains_spatial_coefficients<Gains, Scalar, ring_coefficient_words(kSpatialSize)>();
    static constexpr std::array<Scalar, ring_coefficient_words(kOutletSize)> kOutletCoefficients =
        detail::gains_outlet_coefficients<Gains, Scalar, ring_coefficient_words(kOutletSize)>();
    static constexpr std::array<Scalar, ring_coefficient_words(kInputSize)> kInputCoefficients =
        detail::gains_input_coefficients<Gains, Scalar, ring_coefficient_words(kInputSize)>();
    static constexpr double kImplicitFactor = implicit_input_factor(kShape, Gains::j0.data());
    static_assert(kImplicitFactor != 0.0,
                  "pide::Controller: 1 - c_0 == 0 (c_0 = w_0 T J(0,0), the lag-0 input coefficient, is 1): "
                  "the implicit input term U_k (1 - c_0) = ... cannot be solved");
    static constexpr Scalar kImplicitGain =
        static_cast<Scalar>(kImplicitFactor != 0.0 ? 1.0 / kImplicitFactor : 0.0);
    static constexpr OutputStage<Scalar> kOutputStage{
        static_cast<Scalar>(Gains::period_s / (Gains::output_filter_tau_s + Gains::period_s)),
        static_cast<Scalar>(Gains::output_filter_tau_s / (Gains::output_filter_tau_s + Gains::period_s)),
        Gains::saturation_enabled, static_cast<Scalar>(Gains::saturation_lo),
        static_cast<Scalar>(Gains::saturation_hi)};

    Controller() noexcept { reset(); }

    /// samples[j] = u(y_j, t_k), j = 0..sensor_count-1 (the last is the outlet u(1, t_k)).
    /// Returns the input to apply for the next period.
    Scalar step(const Scalar* samples) noexcept { return core_.step(law_tables(), buffers(), samples); }
    Scalar step(const std::array<Scalar, sensor_count>& samples) noexcept { return step(samples.data()); }

    /// Zero history, counters and status.
    void reset() noexcept { core_.reset(law_tables(), buffers()); }

    /// Bumpless start from a known past (after reset()): input_at_lag(l) = U(t_0 - l T),
    /// l = 1..kInputSize; outlet_at_lag(l) = u(1, t_0 - l T), l = 1..kOutletSize-1.
    template <class InputAtLag, class OutletAtLag>
    void preload(InputAtLag&& input_at_lag, OutletAtLag&& outlet_at_lag) noexcept {
        core_.preload(law_tables(), buffers(), input_at_lag, outlet_at_lag);
    }

    const StepStatus& last_status() const noexcept { return core_.last_status(); }
    void set_fault_policy(const FaultPolicy<Scalar>& policy) noexcept { core_.set_fault_policy(policy); }
    const FaultPolicy<Scalar>& fault_policy() const noexcept { return core_.fault_policy(); }
    Scalar last_applied() const noexcept { return core_.last_applied(); }

    /// The coefficient tables the step reads (zero-padded, history_ring.hpp), for inspection.
    static constexpr LawTables<Scalar> law_tables() noexcept {
        return LawTables<Scalar>{kSpatialCoefficients.data(), kShape.spatial.row_width, kShape.spatial.history_rows,
                                 kOutletCoefficients.data(),  kOutletSize,
                                 kInputCoefficients.data(),   kInputSize,
                                 kImplicitGain,               kOutputStage};
    }
private:
    LawBuffers<Scalar> buffers() noexcept {
        return LawBuffers<Scalar>{sensor_rows_.data(), outlet_.data(), input_.data()};
    }

    std::array<Scalar, ring_storage_words(kSpatialSize)> sensor_rows_{};
    std::array<Scalar, ring_storage_words(kOutletSize)> outlet_{};
    std::array<Scalar, ring_storage_words(kInputSize)> input_{};
    ControllerCore<Scalar> core_{};
};

}  // namespace pide
