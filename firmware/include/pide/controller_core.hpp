// pide/controller_core.hpp - one implementation of the controller step, on
// tables and buffers given by pointers (used by pide::Controller with fixed
// arrays and by pide::RuntimeController on the host).
//
// Per step k, with samples u(y_j, t_k), j = 0..M-1 (j = M-1 is the outlet):
//
//     rows   <- push the M-1 sensor samples     (bad sample: sensor's last good value)
//     y      = u(1, t_k)                        (bad sample: last good outlet value)
//     outlet <- push y, or with outlet_jump_lag N_o > 0 (outlet feedback)
//               z = y - (U_{k-N_o} - U_{k-N_o-1})/2    (from the input ring, lags N_o, N_o+1 <= L_i - 1;
//                                                     y where z would overflow)
//     A      = sum over the three rings of coefficients x history, two runs of
//              whole dot blocks per ring, one set of lanes  (input holds U_{k-1}, U_{k-2}, ...);
//              with exponential history sums (LawTables::outlet_sums, input_sums) the outlet
//              and input rings are summed by the block recursion of exponential_history.hpp
//     U_cmd  = A / (1 - c_0)                             (law_tables.hpp)
//     U_f    = (1 - a) U_{k-1} + a U_cmd,  a = T/(tau + T)   (a = 1: no filter, U_f = U_cmd exactly)
//     U_k    = clamp(U_f, lo, hi)  if saturation (not for NaN), or safe_output in the safe state
//     input  <- push U_k;  return U_k
//
// Buffers (all rings grow downwards and end in a 7-word mirror, history_ring.hpp;
// each coefficient table is zero-padded to a multiple of 8 entries):
//
//     sensor_history [L_s (M-1) + 7]  ring of rows, one row = the M-1 sensor samples of one period
//     outlet_history [L_o + 7]        u(1, t_k - l T), l = 0..L_o-1
//     input_history  [L_i - 1 + 7]    U_{k-l},         l = 1..L_i-1 (the applied values)
//
// Bad samples, the clamp and the safe state are handled with integer masks
// (finite.hpp) and the bad-outlet run saturates at UINT32_MAX, so the
// instruction path does not depend on the data. Nor does it depend on the ring
// heads: the slots of fixed lags are selects, each ring read and the jump-ring
// copy cost the same instructions at every head (history_ring.hpp,
// jump_history.hpp). The one exception is the first step after reset() of a
// law with L_s > 1 sensor rows: it primes the older rows with its samples
// (the best guess of the unseen upstream past); with L_s = 1, and in outlet
// feedback, there is nothing to prime and no branch.
//
// PIDE_ALWAYS_INLINE makes the compiler inline the step into
// pide::Controller::step, where the table sizes are compile-time constants.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "pide/exponential_history.hpp"
#include "pide/finite.hpp"
#include "pide/gains_format.hpp"
#include "pide/history_ring.hpp"
#include "pide/jump_history.hpp"
#include "pide/law_tables.hpp"
#include "pide/status.hpp"

#ifndef PIDE_ALWAYS_INLINE
#if defined(__GNUC__)
#define PIDE_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define PIDE_ALWAYS_INLINE inline
#endif
#endif

namespace pide {

/// The input before t_0, as preload() is told: held by a zero-order hold of this period on the
/// sampling instants (the past a controller of this period applied; its steps sit on the
/// samples), or continuous (no steps: the half jumps of the past are 0, and the first one is
/// U_0 against U(t_0 - T)).
enum class PastInput : std::uint8_t { held, continuous };

template <class Scalar>
struct OutputStage {
    Scalar filter_gain = Scalar(1);  ///< a = T/(tau + T); 1 means no filter
    Scalar hold_gain = Scalar(0);    ///< 1 - a
    bool saturation_enabled = false;
    Scalar saturation_lo = Scalar(0);
    Scalar saturation_hi = Scalar(0);
    bool command_check_enabled = false;  ///< flag a command outside [command_lo, command_hi]
    Scalar command_lo = Scalar(0);       ///< -command_limit, or saturation_lo
    Scalar command_hi = Scalar(0);       ///< command_limit, or saturation_hi
};

template <class Scalar>
struct LawTables {                                 // coefficient tables hold ring_coefficient_words(taps) entries
    const Scalar* spatial_coefficients = nullptr;  ///< [ceil8(sensor_row_count * sensor_row_width)], lag-major
    std::size_t sensor_row_width = 0;              ///< M-1 sensors per row
    std::size_t sensor_row_count = 0;              ///< L_s >= 1 rows (lags 0..L_s-1)
    const Scalar* outlet_coefficients = nullptr;   ///< [ceil8(outlet_tap_count)], lags 0..
    std::size_t outlet_tap_count = 0;              ///< L_o >= 1
    const Scalar* input_coefficients = nullptr;    ///< [ceil8(input_tap_count)], lags 1..
    std::size_t input_tap_count = 0;               ///< L_i - 1 >= 1
    Scalar implicit_gain = Scalar(1);              ///< 1 / (1 - c_0)
    std::size_t outlet_jump_lag = 0;               ///< N_o > 0: the outlet ring holds y - (U_{k-N_o} - U_{k-N_o-1})/2
    // hold_midpoint (jump_history.hpp): samples corrected by the half jumps of the jump ring
    std::size_t inlet_lag = 0;     ///< N: input lag entering the plant (lags N, N+1 give the half jump)
    std::size_t jump_stride = 0;   ///< q: jump-ring lags from one sensor to the next
    std::size_t jump_slots = 0;    ///< J > 0: the jump ring is used (0: it is not)
    std::size_t jump_end_lag = 0;  ///< (1 + D2)/T: jump lag of the outlet sample at lag D2/T
    /// [jump_slots - jump_end_lag] weights of the half jumps at jump lags jump_end_lag + m
    /// (the header's jump_correction: one-sided outlet values at the windows' ends)
    const Scalar* jump_coefficients = nullptr;
    OutputStage<Scalar> output{};
    SampleRange<Scalar> sample_range{};  ///< read by step<true> only
    /// history_sums = exponential: the outlet and input sums by exponential_history.hpp
    /// instead of the dot products (their coefficient tables are then not read).
    const ExponentialTables<Scalar>* outlet_sums = nullptr;
    const ExponentialTables<Scalar>* input_sums = nullptr;
};

template <class Scalar>
struct LawBuffers {                            // each ring holds ring_storage_words(taps) words
    Scalar* sensor_history = nullptr;          ///< [sensor_row_count * sensor_row_width + 7]
    Scalar* outlet_history = nullptr;          ///< [outlet_tap_count + 7]
    Scalar* input_history = nullptr;           ///< [input_tap_count + 7]
    Scalar* jump_history = nullptr;            ///< [jump_slots + 7], or none
    ExponentialBuffers<Scalar> outlet_sums{};  ///< with LawTables::outlet_sums
    ExponentialBuffers<Scalar> input_sums{};   ///< with LawTables::input_sums
};

/// The output stage of a header's settings: a = T/(tau + T), the saturation
/// limits, and the command range that raises kCommandOutOfRange (command_limit,
/// else the saturation range, else none).
template <class Scalar>
constexpr OutputStage<Scalar> make_output_stage(const GainsSettings& s) {
    const double filter_gain = s.period_s / (s.output_filter_tau_s + s.period_s);
    const double hold_gain = s.output_filter_tau_s / (s.output_filter_tau_s + s.period_s);
    OutputStage<Scalar> o{static_cast<Scalar>(filter_gain), static_cast<Scalar>(hold_gain), s.saturation_enabled,
                          static_cast<Scalar>(s.saturation_lo), static_cast<Scalar>(s.saturation_hi)};
    o.command_check_enabled = s.command_limit_enabled || s.saturation_enabled;
    o.command_lo = static_cast<Scalar>(s.command_limit_enabled ? -s.command_limit : s.saturation_lo);
    o.command_hi = static_cast<Scalar>(s.command_limit_enabled ? s.command_limit : s.saturation_hi);
    return o;
}

/// The sensor range of a header's settings (disabled: only non-finite samples are bad).
template <class Scalar>
constexpr SampleRange<Scalar> make_sample_range(const GainsSettings& s) {
    return SampleRange<Scalar>{s.sensor_range_enabled, static_cast<Scalar>(s.sensor_range_lo),
                               static_cast<Scalar>(s.sensor_range_hi)};
}

template <class Scalar>
class ControllerCore {
public:
    void reset(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b) noexcept {
        for (std::size_t i = 0; i < ring_storage_words(t.sensor_row_count * t.sensor_row_width); ++i)
            b.sensor_history[i] = Scalar(0);
        for (std::size_t i = 0; i < ring_storage_words(t.outlet_tap_count); ++i) b.outlet_history[i] = Scalar(0);
        for (std::size_t i = 0; i < ring_storage_words(t.input_tap_count); ++i) b.input_history[i] = Scalar(0);
        if (t.jump_slots > 0)
            for (std::size_t i = 0; i < ring_storage_words(t.jump_slots); ++i) b.jump_history[i] = Scalar(0);
        jump_head_ = 0;
        inlet_previous_ = Scalar(0);
        row_head_ = 0;
        outlet_head_ = 0;
        input_head_ = 0;
        applied_ = Scalar(0);
        last_outlet_ = Scalar(0);
        primed_ = false;
        status_ = StepStatus{};
        if (t.outlet_sums != nullptr) exponential_reset(*t.outlet_sums, b.outlet_sums);
        if (t.input_sums != nullptr) exponential_reset(*t.input_sums, b.input_sums);
        input_sum_ = Scalar(0);
        continuous_steps_ = 0;
    }

    /// input_at_lag(l) = U(t_0 - l T), l = 1..input_tap_count; outlet_at_lag(l) =
    /// u(1, t_0 - l T), l = 1..outlet_tap_count-1 (lag 0 is the first step's sample).
    /// Non-finite values are stored as 0. With outlet_jump_lag N_o > 0 the outlet ring gets
    /// z at lag l from outlet_at_lag(l) and input_at_lag(l + N_o), input_at_lag(l + N_o + 1),
    /// lags past the input ring included (up to outlet_tap_count + N_o): the past is taken
    /// as the input the caller gives, 0 where it is unknown (no jump there). With the jump
    /// ring (hold_midpoint) it gets the half jumps of input lags N + 1 .. N + J. With
    /// PastInput::continuous every half jump of the past is 0, the stored ones and those the
    /// next N (jump ring) or M (outlet ring) steps would take from the preloaded input; the input
    /// ring holds the mean of each period of the past, the trapezoid of input_at_lag(l) and
    /// input_at_lag(l - 1) (input_at_lag(0) = U(t_0), asked only then), and last_applied() is U(t_0).
    template <class InputAtLag, class OutletAtLag>
    void preload(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b, InputAtLag&& input_at_lag,
                 OutletAtLag&& outlet_at_lag, PastInput past = PastInput::held) noexcept {
        const bool held = past == PastInput::held;
        const auto past_half_jump = [&](std::size_t newer_lag) {
            return held ? half_difference(finite_or_zero(input_at_lag(newer_lag)),
                                          finite_or_zero(input_at_lag(newer_lag + 1)))
                        : Scalar(0);
        };
        input_head_ = 0;
        // A held past is its samples; a continuous one holds each period's mean, (U(lag l) + U(lag l - 1))/2.
        Scalar newer = held ? Scalar(0) : finite_or_zero(input_at_lag(std::size_t{0}));
        applied_ = newer;
        for (std::size_t l = 1; l <= t.input_tap_count; ++l) {
            const Scalar sample = finite_or_zero(input_at_lag(l));
            b.input_history[l - 1] = held ? sample : Scalar(0.5) * sample + Scalar(0.5) * newer;
            newer = sample;
        }
        ring_refresh_mirror(b.input_history, t.input_tap_count);
        if (held) applied_ = b.input_history[0];
        // The next push writes lag 0 at slot outlet_tap_count-1; lag l then sits at slot l-1.
        outlet_head_ = 0;
        const std::size_t m = t.outlet_jump_lag;
        for (std::size_t l = 1; l < t.outlet_tap_count; ++l) {
            const Scalar y = finite_or_zero(outlet_at_lag(l));
            if (l == 1) last_outlet_ = y;
            // State feedback (m = 0) stores y and reads no input past its ring.
            b.outlet_history[l - 1] = m == 0 ? y : jump_corrected(y, past_half_jump(l + m));
        }
        ring_refresh_mirror(b.outlet_history, t.outlet_tap_count);
        if (t.outlet_sums != nullptr)
            exponential_prime(*t.outlet_sums, b.outlet_sums, b.outlet_history, t.outlet_tap_count, outlet_head_);
        if (t.input_sums != nullptr) {
            exponential_prime(*t.input_sums, b.input_sums, b.input_history, t.input_tap_count, input_head_);
            input_sum_ = exponential_sum(*t.input_sums, b.input_sums, b.input_history, t.input_tap_count, input_head_);
        }
        continuous_steps_ = held ? 0 : t.jump_slots > 0 ? t.inlet_lag : m;
        if (t.jump_slots == 0) return;
        // Jump lag l (after the first step's push) at slot l-1: h = (U(lag l + N) - U(lag l + N + 1))/2.
        jump_head_ = 0;
        const std::size_t n = t.inlet_lag;
        for (std::size_t l = 1; l < t.jump_slots; ++l) b.jump_history[l - 1] = past_half_jump(l + n);
        ring_refresh_mirror(b.jump_history, t.jump_slots);
        inlet_previous_ = finite_or_zero(input_at_lag(n + 1));
    }

    /// kCheckRange: samples outside t.sample_range are bad too (the header's sensor_range).
    /// The stages in order: the sensor row, the outlet sample, the law's sum, the output
    /// stage, the input ring.
    template <bool kCheckRange = false>
    PIDE_ALWAYS_INLINE Scalar step(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b,
                                   const Scalar* samples) noexcept {
        StepStatus& st = status_;
        std::uint32_t flags = kStatusOk;
        Scalar outlet_half_jump_now = Scalar(0);
        const std::uint32_t bad_sensors = push_sensor_row<kCheckRange>(t, b, samples, outlet_half_jump_now);
        flags |= bad_sensors != 0 ? kSensorSampleBad : kStatusOk;
        const std::uint32_t bad_outlet =
            push_outlet_sample<kCheckRange>(t, b, samples[t.sensor_row_width], outlet_half_jump_now);
        flags |= bad_outlet != 0 ? kOutletSampleBad : kStatusOk;
        st.consecutive_bad_outlet = detail::saturating_increment_or_zero(st.consecutive_bad_outlet, bad_outlet);

        const Scalar command = law_sum(t, b) * t.implicit_gain;
        std::uint32_t safe = 0;
        const Scalar applied = output_stage(t.output, command, flags, safe);
        push_input(t, b, applied);

        st.flags = flags;
        st.bad_samples = bad_sensors + bad_outlet;
        st.total_bad_samples = saturating_add(st.total_bad_samples, st.bad_samples);
        st.total_safe_steps = saturating_add(st.total_safe_steps, safe);
        return applied;
    }

    const StepStatus& last_status() const noexcept { return status_; }
    const FaultPolicy<Scalar>& fault_policy() const noexcept { return policy_; }
    void set_fault_policy(const FaultPolicy<Scalar>& policy) noexcept {
        policy_ = policy;
        if (policy_.max_bad_outlet_steps == 0) policy_.max_bad_outlet_steps = 1;
        if (!is_finite(policy_.safe_output)) policy_.safe_output = Scalar(0);
    }
    /// The input applied by the last step (or preloaded U(t_0 - T)).
    Scalar last_applied() const noexcept { return applied_; }

private:
    /// The M-1 sensor samples as the newest row (bad ones: the sensor's last good value), the
    /// inlet's half jump with hold_midpoint (half_jump_now: that of the outlet sample now).
    /// Returns the number of bad sensor samples.
    template <bool kCheckRange>
    PIDE_ALWAYS_INLINE std::uint32_t push_sensor_row(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b,
                                                     const Scalar* samples, Scalar& half_jump_now) noexcept {
        const std::size_t width = t.sensor_row_width;
        const Scalar* previous_row = b.sensor_history + row_head_ * width;
        row_head_ = ring_previous_slot(row_head_, t.sensor_row_count);
        Scalar* row = b.sensor_history + row_head_ * width;
        std::uint32_t bad_sensors = 0;
        if (t.jump_slots > 0) {
            push_inlet_jump(t, b);
            bad_sensors =
                copy_jump_corrected<kCheckRange>(samples, previous_row, row, width, b.jump_history, jump_head_,
                                                 t.jump_slots, t.jump_stride, t.sample_range.lo, t.sample_range.hi);
            half_jump_now = b.jump_history[jump_slot(jump_head_, width * t.jump_stride, t.jump_slots)];
        } else if constexpr (kCheckRange) {
            bad_sensors = copy_in_range(samples, previous_row, row, width, t.sample_range.lo, t.sample_range.hi);
        } else {
            bad_sensors = copy_finite(samples, previous_row, row, width);
        }
        // Older rows to prime only with L_s > 1 rows of samples (no branch otherwise, outlet feedback included).
        if (width != 0 && t.sensor_row_count > 1 && !primed_) prime_rows(t, b);
        ring_refresh_mirror(b.sensor_history, t.sensor_row_count * width);
        return bad_sensors;
    }

    /// The outlet sample y (bad: the last good one) into the outlet ring, as the mean of the two
    /// sides of the jump on it (hold_midpoint, or outlet feedback's z). Returns 1 when y is bad.
    template <bool kCheckRange>
    PIDE_ALWAYS_INLINE std::uint32_t push_outlet_sample(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b,
                                                        Scalar y, Scalar half_jump_now) noexcept {
        outlet_head_ = ring_previous_slot(outlet_head_, t.outlet_tap_count);
        std::uint32_t bad_outlet = 0;
        if constexpr (kCheckRange)
            last_outlet_ = in_range_or(y, t.sample_range.lo, t.sample_range.hi, last_outlet_, bad_outlet);
        else
            last_outlet_ = finite_or(y, last_outlet_, bad_outlet);
        if (t.jump_slots > 0)
            b.outlet_history[outlet_head_] = jump_corrected(last_outlet_, half_jump_now);
        else
            b.outlet_history[outlet_head_] =
                t.outlet_jump_lag == 0 ? last_outlet_ : jump_corrected(last_outlet_, held_jump(outlet_half_jump(t, b)));
        continuous_steps_ -= continuous_steps_ != 0 ? 1u : 0u;
        ring_refresh_mirror(b.outlet_history, t.outlet_tap_count);
        return bad_outlet;
    }

    /// A = the three rings' dot products (or the exponential sums) plus the jump correction.
    PIDE_ALWAYS_INLINE Scalar law_sum(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b) noexcept {
        const std::size_t width = t.sensor_row_width;
        DotLanes<Scalar> acc;
        ring_accumulate(acc, t.spatial_coefficients, b.sensor_history, t.sensor_row_count * width, row_head_ * width);
        Scalar sums = Scalar(0);
        if (t.outlet_sums != nullptr)
            sums += exponential_step(*t.outlet_sums, b.outlet_sums, b.outlet_history, t.outlet_tap_count, outlet_head_);
        else
            ring_accumulate(acc, t.outlet_coefficients, b.outlet_history, t.outlet_tap_count, outlet_head_);
        if (t.input_sums != nullptr)
            sums += input_sum_;  // advanced when U_{k-1} entered the ring
        else
            ring_accumulate(acc, t.input_coefficients, b.input_history, t.input_tap_count, input_head_);
        Scalar sum = lanes_total(acc) + sums;
        for (std::size_t m = t.jump_end_lag; m < t.jump_slots; ++m)
            sum += t.jump_coefficients[m - t.jump_end_lag] * b.jump_history[jump_slot(jump_head_, m, t.jump_slots)];
        return sum;
    }

    /// The command through the filter, the clamp and the safe state (safe = 1 when safe_output
    /// is applied); adds the output flags.
    PIDE_ALWAYS_INLINE Scalar output_stage(const OutputStage<Scalar>& o, Scalar command, std::uint32_t& flags,
                                           std::uint32_t& safe) const noexcept {
        const std::uint32_t command_out = static_cast<std::uint32_t>(o.command_check_enabled) &
                                          (is_nan_bit(command) ^ 1u) &
                                          out_of_range(command, o.command_lo, o.command_hi);
        flags |= command_out * kCommandOutOfRange;
        std::uint32_t clipped = 0;
        Scalar applied = clamp_select(o.hold_gain * applied_ + o.filter_gain * command, o.saturation_lo,
                                      o.saturation_hi, static_cast<std::uint32_t>(o.saturation_enabled), clipped);
        flags |= clipped * kSaturated;
        const std::uint32_t command_bad = not_finite(applied);
        safe = command_bad | static_cast<std::uint32_t>(status_.consecutive_bad_outlet >= policy_.max_bad_outlet_steps);
        flags |= command_bad != 0 ? kCommandNotFinite : kStatusOk;
        flags |= safe != 0 ? kSafeOutput : kStatusOk;
        return select_fallback(safe, applied, policy_.safe_output);
    }

    /// U_k into the input ring (and the exponential input sum advanced on it).
    PIDE_ALWAYS_INLINE void push_input(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b,
                                       Scalar applied) noexcept {
        input_head_ = ring_previous_slot(input_head_, t.input_tap_count);
        b.input_history[input_head_] = applied;
        ring_refresh_mirror(b.input_history, t.input_tap_count);
        if (t.input_sums != nullptr)
            input_sum_ = exponential_step(*t.input_sums, b.input_sums, b.input_history, t.input_tap_count, input_head_);
        applied_ = applied;
    }

    /// x as Scalar when it is finite and in Scalar's range, else 0 (checked before the conversion).
    template <class Value>
    static Scalar finite_or_zero(Value x) noexcept {
        const double v = static_cast<double>(x);
        const double largest = static_cast<double>(std::numeric_limits<Scalar>::max());
        return v >= -largest && v <= largest ? static_cast<Scalar>(v) : Scalar(0);
    }
    /// (U_{k-N_o} - U_{k-N_o-1})/2 during step k (the input ring holds U_{k-l} at slot head + l - 1,
    /// mod its length; lag N_o + 1 may be the first mirror word).
    Scalar outlet_half_jump(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b) const noexcept {
        const std::size_t n = t.input_tap_count;
        const std::size_t unwrapped = input_head_ + t.outlet_jump_lag - 1;
        const std::size_t slot = unwrapped >= n ? unwrapped - n : unwrapped;
        return half_difference(b.input_history[slot], b.input_history[slot + 1]);
    }
    /// Pushes h_k = (U_{k-N} - U_{k-N-1})/2 onto the jump ring (U_{k-N} is input lag N now,
    /// U_{k-N-1} was input lag N a step ago).
    void push_inlet_jump(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b) noexcept {
        const Scalar entering = b.input_history[jump_slot(input_head_, t.inlet_lag - 1, t.input_tap_count)];
        jump_head_ = ring_previous_slot(jump_head_, t.jump_slots);
        b.jump_history[jump_head_] = held_jump(half_difference(entering, inlet_previous_));
        ring_refresh_mirror(b.jump_history, t.jump_slots);
        inlet_previous_ = entering;
    }
    /// h, or 0 while the newest half jump still lies in a continuous past (PastInput).
    Scalar held_jump(Scalar h) const noexcept {
        return select_fallback(static_cast<std::uint32_t>(continuous_steps_ != 0), h, Scalar(0));
    }
    static std::uint32_t saturating_add(std::uint32_t a, std::uint32_t b) noexcept {
        const std::uint32_t sum = a + b;
        return sum < a ? UINT32_MAX : sum;
    }
    void prime_rows(const LawTables<Scalar>& t, const LawBuffers<Scalar>& b) noexcept {
        const Scalar* row = b.sensor_history + row_head_ * t.sensor_row_width;
        for (std::size_t r = 0; r < t.sensor_row_count; ++r) {
            if (r == row_head_) continue;
            for (std::size_t j = 0; j < t.sensor_row_width; ++j) b.sensor_history[r * t.sensor_row_width + j] = row[j];
        }
        primed_ = true;
    }

    std::size_t row_head_ = 0;
    std::size_t outlet_head_ = 0;
    std::size_t input_head_ = 0;
    std::size_t jump_head_ = 0;
    Scalar inlet_previous_ = Scalar(0);  ///< U_{k-1-N}: input lag N of the previous step (hold_midpoint)
    Scalar applied_ = Scalar(0);
    Scalar last_outlet_ = Scalar(0);    ///< the last good outlet sample y
    Scalar input_sum_ = Scalar(0);      ///< exponential input sum over the ring as it is (next step's)
    std::size_t continuous_steps_ = 0;  ///< steps whose newest half jump lies in a continuous past
    bool primed_ = false;
    StepStatus status_{};
    FaultPolicy<Scalar> policy_{};
};

}  // namespace pide
