// pide/runtime_controller.hpp - the host-side controller for tables known at
// run time (host_sim, tools; target pide::firmware_host). The API of every
// controller (controller_front_end.hpp), the same coefficient builder
// (law_coefficients.hpp) and the same step (controller_core.hpp) as
// pide::Controller; coefficients and histories live in std::vector,
// allocated once in the constructor, never in step().
//
//     pide::RuntimeParameters p;                     // pide::GainsSettings plus the tables
//     p.period_s = 0.01; p.input_delay_s = 1; p.state_delay_s = 2; p.sensor_count = 101;
//     p.j1 = ...; p.g1 = ...; p.j0 = ...;            // lengths: pide::table_lengths(p)
//     pide::RuntimeController<double> c(p);          // throws std::invalid_argument naming the broken rule
//     double u = c.step(samples.data());             // samples: sensor_count values, last = u(1, t_k)
//
// Outlet feedback (p.feedback = Feedback::outlet, sensor_count 1) takes p.k_y,
// p.k_u and p.outlet_jump_lag instead of the kernel tables, and step() reads
// the raw outlet sample alone and forms the jump-corrected z_k itself (the law
// of pide/outlet_controller.hpp); preload() takes raw y as well.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "pide/controller_front_end.hpp"
#include "pide/gains_format.hpp"
#include "pide/gains_header.hpp"
#include "pide/law_coefficients.hpp"
#include "pide/layout.hpp"
#include "pide/status.hpp"

namespace pide {

/// Everything a generated gains header holds, as run-time values: the
/// settings (pide/gains_format.hpp) and the tables, each of its
/// table_lengths(settings) length.
struct RuntimeParameters : GainsSettings {
    std::vector<double> j1;                  ///< J(1, y_i) at the spatial nodes (pide/layout.hpp)
    std::vector<double> g1;                  ///< G(1, 1 - lag_m/D2) at the outlet history lags
    std::vector<double> j0;                  ///< J(lag_m/D1, 0) at the input history lags
    std::vector<double> spatial_correction;  ///< pide::gains::build_source_correction(...).spatial
    std::vector<double> outlet_correction;   ///< pide::gains::build_source_correction(...).outlet
    std::vector<double> k_y;                 ///< outlet feedback: weights of y(t - l T), l = 0..L_y-1
    std::vector<double> k_u;                 ///< outlet feedback: weights of U(t - l T), l = 0..L_u-1 (k_u[0] implicit)
    std::vector<double> outlet_history_sums;  ///< history_sums = exponential: encoded (pide/exponential_history.hpp)
    std::vector<double> input_history_sums;   ///< history_sums = exponential: encoded
    std::vector<double> jump_correction;      ///< hold_midpoint: R weights of the half jumps (one-sided ends)
    std::uint32_t max_bad_outlet_steps = FaultPolicy<double>{}.max_bad_outlet_steps;
    double safe_output = 0.0;

    /// The table members in kGainsTables order (const or not, as p is).
    template <class Self>
    static auto in_order(Self& p) -> std::array<decltype(&p.j1), kGainsTableCount> {
        return {&p.j1,
                &p.g1,
                &p.j0,
                &p.spatial_correction,
                &p.outlet_correction,
                &p.k_y,
                &p.k_u,
                &p.outlet_history_sums,
                &p.input_history_sums,
                &p.jump_correction};
    }
    /// The tables in kGainsTables order.
    const std::vector<double>& table(GainsTable t) const { return *in_order(*this)[static_cast<std::size_t>(t)]; }
    std::vector<double>& table(GainsTable t) { return *in_order(*this)[static_cast<std::size_t>(t)]; }

    /// The tables' data in kGainsTables order, as the contract and the law builder read them.
    struct TablePointers {
        const double* of[kGainsTableCount] = {};
    };
    TablePointers table_pointers() const {
        TablePointers t;
        for (const GainsTableSpec& spec : kGainsTables)
            t.of[static_cast<std::size_t>(spec.table)] = table(spec.table).data();
        return t;
    }
};

/// A generated header's settings and tables as run-time values (the same law, for tools and tests).
template <class Gains>
RuntimeParameters runtime_parameters_of() {
    RuntimeParameters p;
    static_cast<GainsSettings&>(p) = detail::header_settings<Gains>();
    const TableLengths stored = detail::header_stored_lengths<Gains>();
    for (const GainsTableSpec& spec : kGainsTables) {
        const auto* values = detail::HeaderTables<Gains>::kPointers[static_cast<std::size_t>(spec.table)];
        p.table(spec.table).assign(values, values + stored[spec.table]);
    }
    return p;
}

template <class Scalar>
class RuntimeController : public ControllerFrontEnd<RuntimeController<Scalar>, Scalar> {
    friend ControllerFrontEnd<RuntimeController<Scalar>, Scalar>;

public:
    static constexpr SampleRangeCheck kSampleRangeCheck = SampleRangeCheck::from_tables;

    explicit RuntimeController(const RuntimeParameters& p) : shape_(validated_shape(p)) {
        spatial_coefficients_.assign(ring_coefficient_words(shape_.spatial_tap_count()), Scalar(0));
        outlet_coefficients_.assign(ring_coefficient_words(shape_.outlet_tap_count()), Scalar(0));
        input_coefficients_.assign(ring_coefficient_words(shape_.input_tap_count()), Scalar(0));
        jump_coefficients_.assign(shape_.jump_correction_length(), Scalar(0));
        const RuntimeParameters::TablePointers tables = p.table_pointers();
        build_law_coefficients(p, shape_, tables.of,
                               LawCoefficientBuffers<Scalar>{spatial_coefficients_.data(), outlet_coefficients_.data(),
                                                             input_coefficients_.data(), jump_coefficients_.data()});
        LawCoefficients<Scalar> c;
        c.spatial = spatial_coefficients_.data();
        c.outlet = outlet_coefficients_.data();
        c.input = input_coefficients_.data();
        c.jump = jump_coefficients_.data();
        c.implicit_gain = implicit_gain<Scalar>(p, shape_, tables.of);
        require(all_representable(spatial_coefficients_) && all_representable(outlet_coefficients_) &&
                    all_representable(input_coefficients_) && all_representable(jump_coefficients_) &&
                    std::isfinite(c.implicit_gain),
                "a law coefficient or the implicit gain overflows the controller's scalar type");
        if (p.history_sums == HistorySums::exponential) {
            outlet_sums_.decode(p.outlet_history_sums, outlet_coefficients_, shape_.outlet_tap_count());
            input_sums_.decode(p.input_history_sums, input_coefficients_, shape_.input_tap_count());
            c.outlet_sums = &outlet_sums_.tables;
            c.input_sums = &input_sums_.tables;
        }
        tables_ = make_law_tables(p, shape_, c);
        sensor_history_.assign(ring_storage_words(shape_.spatial_tap_count()), Scalar(0));
        outlet_history_.assign(ring_storage_words(shape_.outlet_tap_count()), Scalar(0));
        input_history_.assign(ring_storage_words(shape_.input_tap_count()), Scalar(0));
        if (shape_.jump_slots > 0) jump_history_.assign(ring_storage_words(shape_.jump_slots), Scalar(0));
        FaultPolicy<Scalar> policy;
        policy.max_bad_outlet_steps = p.max_bad_outlet_steps;
        policy.safe_output = static_cast<Scalar>(p.safe_output);
        this->set_fault_policy(policy);
        this->reset();
    }

    // The tables point into this object's vectors.
    RuntimeController(const RuntimeController&) = delete;
    RuntimeController& operator=(const RuntimeController&) = delete;

    /// samples: sensor_count() values, the last u(1, t_k) (outlet feedback: the outlet sample alone).
    Scalar step(const Scalar* samples) noexcept { return this->step_samples(samples); }
    Scalar step(const std::vector<Scalar>& samples) noexcept { return step(samples.data()); }

    /// The law's shape, and the coefficient tables the step reads (zero-padded, history_ring.hpp).
    const LawShape& law_shape() const noexcept { return shape_; }
    const LawTables<Scalar>& law_tables() const noexcept { return tables_; }

private:
    static void require(bool ok, const std::string& what) {
        if (!ok) throw std::invalid_argument("pide::RuntimeController: " + what);
    }
    /// The contract's check (pide::check_gains), with the values that break it.
    static LawShape validated_shape(const RuntimeParameters& p) {
        TableLengths stored;
        for (const GainsTableSpec& spec : kGainsTables) stored[spec.table] = p.table(spec.table).size();
        const GainsCheck check =
            check_gains(static_cast<const GainsSettings&>(p), stored, stored, p.table_pointers().of);
        if (check.ok()) return pide::law_shape(p);
        std::string what = gains_rule_message(check.rule);
        const GainsTableSpec& spec = kGainsTables[static_cast<std::size_t>(check.table)];
        switch (check.rule) {
        case GainsRule::declared_length_mismatch:
        case GainsRule::table_length_mismatch:
            what = std::string("table ") + spec.name + " has " + std::to_string(stored[check.table]) +
                   " values, expected " + std::to_string(table_lengths(p)[check.table]) + " (" + spec.length_name +
                   ": " + spec.length_meaning + ")";
            break;
        case GainsRule::table_value_not_finite:
            what = std::string("table ") + spec.name + " holds a non-finite value";
            break;
        default:
            what += " (period_s = " + std::to_string(p.period_s) +
                    ", input_delay_s = " + std::to_string(p.input_delay_s) +
                    ", state_delay_s = " + std::to_string(p.state_delay_s) +
                    ", sensor_count = " + std::to_string(p.sensor_count) +
                    ", reconstruction_factor = " + std::to_string(p.reconstruction_factor) +
                    ", output_filter_tau_s = " + std::to_string(p.output_filter_tau_s) +
                    ", input_filter_count = " + std::to_string(p.input_filter_count) +
                    ", outlet_jump_lag = " + std::to_string(p.outlet_jump_lag) + ")";
            break;
        }
        require(false, what);
        return LawShape{};
    }
    static bool all_representable(const std::vector<Scalar>& v) {
        for (Scalar x : v)
            if (!std::isfinite(x)) return false;
        return true;
    }
    /// One ring's exponential sums: decoded tables and their state.
    struct ExponentialRing {
        std::vector<ExponentialSegment> segments;
        std::vector<RealMode<Scalar>> real;
        std::vector<PairMode<Scalar>> pair;
        std::vector<std::uint32_t> block_lags;   ///< the first lag of each block of direct taps
        std::vector<Scalar> block_coefficients;  ///< their coefficients, kDirectBlockLags per block
        std::vector<Scalar> state;
        std::vector<std::uint32_t> phases;
        ExponentialTables<Scalar> tables{};

        void decode(const std::vector<double>& words, const std::vector<Scalar>& coefficients, std::size_t entries) {
            const EncodedHistoryCounts c = encoded_history_counts(words.data(), words.size(), entries);
            segments.resize(c.segments);
            real.resize(c.real_modes);
            pair.resize(c.pair_modes);
            block_lags.resize(c.direct_blocks);
            block_coefficients.resize(kDirectBlockLags * c.direct_blocks);
            decode_history(words.data(), c, coefficients.data(), segments.data(), real.data(), pair.data(),
                           block_lags.data(), block_coefficients.data());
            state.assign(c.state_words, Scalar(0));
            phases.assign(kSegmentPhaseWords * c.segments, 0);
            tables =
                ExponentialTables<Scalar>{segments.data(),   segments.size(),           real.data(),      pair.data(),
                                          block_lags.data(), block_coefficients.data(), block_lags.size()};
        }
        ExponentialBuffers<Scalar> buffers() noexcept { return {state.data(), phases.data()}; }
    };

    LawBuffers<Scalar> buffers() noexcept {
        return LawBuffers<Scalar>{sensor_history_.data(), outlet_history_.data(),
                                  input_history_.data(),  jump_history_.empty() ? nullptr : jump_history_.data(),
                                  outlet_sums_.buffers(), input_sums_.buffers()};
    }

    LawShape shape_;
    std::vector<Scalar> spatial_coefficients_, outlet_coefficients_, input_coefficients_, jump_coefficients_;
    std::vector<Scalar> sensor_history_, outlet_history_, input_history_, jump_history_;
    LawTables<Scalar> tables_{};
    ExponentialRing outlet_sums_, input_sums_;
    ControllerCore<Scalar> core_{};
};

}  // namespace pide
