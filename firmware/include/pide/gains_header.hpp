// pide/gains_header.hpp - a generated header's `struct Gains` read through the
// contract (pide/gains_format.hpp), shared by pide::Controller (state
// feedback) and pide::OutletController (outlet feedback) (C++17, constexpr).
//
//     header_settings<Gains>()          the header's constants as GainsSettings
//     header_declared_lengths<Gains>()  its length constants, in kGainsTables order
//     header_stored_lengths<Gains>()    its arrays' sizes, in the same order
//     HeaderTables<Gains>::kPointers    its arrays, in the same order
//     check_header<Gains>()             pide::check_gains() of all three and the arrays' values
//
// A header of an older format may lack constants this version reads: it is
// then read as its format_version alone, so the check reports
// format_version_mismatch instead of a missing member.
#pragma once

#include <cstddef>
#include <type_traits>

#include "pide/gains_format.hpp"

namespace pide::detail {

template <class Gains, class = void>
struct has_current_format : std::false_type {};
template <class Gains>
struct has_current_format<Gains, std::void_t<decltype(Gains::feedback), decltype(Gains::k_y), decltype(Gains::k_u),
                                             decltype(Gains::outlet_jump_lag), decltype(Gains::history_sums),
                                             decltype(Gains::outlet_history_sums), decltype(Gains::input_history_sums),
                                             decltype(Gains::jump_correction)>> : std::true_type {};

template <class Gains>
constexpr GainsSettings header_settings() {
    GainsSettings s;
    s.format_version = Gains::format_version;
    if constexpr (has_current_format<Gains>::value) {
        s.input_delay_s = Gains::input_delay_s;
        s.state_delay_s = Gains::state_delay_s;
        s.period_s = Gains::period_s;
        s.sensor_count = Gains::sensor_count;
        s.quadrature = Gains::quadrature;
        s.output_filter_tau_s = Gains::output_filter_tau_s;
        s.saturation_enabled = Gains::saturation_enabled;
        s.saturation_lo = Gains::saturation_lo;
        s.saturation_hi = Gains::saturation_hi;
        s.reconstruction_factor = Gains::reconstruction_factor;
        s.source_correction = Gains::source_correction;
        s.hold_midpoint = Gains::hold_midpoint;
        s.sensor_range_enabled = Gains::sensor_range_enabled;
        s.sensor_range_lo = Gains::sensor_range_lo;
        s.sensor_range_hi = Gains::sensor_range_hi;
        s.command_limit_enabled = Gains::command_limit_enabled;
        s.command_limit = Gains::command_limit;
        s.feedback = Gains::feedback;
        s.outlet_filter_count = Gains::outlet_filter_count;
        s.input_filter_count = Gains::input_filter_count;
        s.outlet_jump_lag = Gains::outlet_jump_lag;
        s.history_sums = Gains::history_sums;
        s.outlet_history_words = Gains::outlet_history_words;
        s.input_history_words = Gains::input_history_words;
    } else if (s.format_version == kGainsFormatVersion) {
        s.format_version = 0;  // claims the current version without its constants
    }
    return s;
}

template <class Gains>
constexpr TableLengths header_declared_lengths() {
    if constexpr (has_current_format<Gains>::value)
        return TableLengths{{Gains::spatial_node_count, Gains::outlet_lag_count, Gains::input_lag_count,
                             Gains::spatial_correction_count, Gains::outlet_correction_count,
                             Gains::outlet_filter_count, Gains::input_filter_count, Gains::outlet_history_words,
                             Gains::input_history_words, Gains::jump_correction_count}};
    return TableLengths{};
}

template <class Gains>
constexpr TableLengths header_stored_lengths() {
    if constexpr (has_current_format<Gains>::value)
        return TableLengths{{Gains::j1.size(), Gains::g1.size(), Gains::j0.size(), Gains::spatial_correction.size(),
                             Gains::outlet_correction.size(), Gains::k_y.size(), Gains::k_u.size(),
                             Gains::outlet_history_sums.size(), Gains::input_history_sums.size(),
                             Gains::jump_correction.size()}};
    return TableLengths{};
}

template <class Gains>
using table_scalar_t = typename Gains::Scalar;

/// The header's arrays in kGainsTables order (a header of the current format).
template <class Gains>
struct HeaderTables {
    static constexpr const table_scalar_t<Gains>* kPointers[kGainsTableCount] = {Gains::j1.data(),
                                                                                 Gains::g1.data(),
                                                                                 Gains::j0.data(),
                                                                                 Gains::spatial_correction.data(),
                                                                                 Gains::outlet_correction.data(),
                                                                                 Gains::k_y.data(),
                                                                                 Gains::k_u.data(),
                                                                                 Gains::outlet_history_sums.data(),
                                                                                 Gains::input_history_sums.data(),
                                                                                 Gains::jump_correction.data()};
};

template <class Gains>
constexpr GainsCheck check_header() {
    const GainsSettings settings = header_settings<Gains>();
    if constexpr (has_current_format<Gains>::value) {
        return check_gains(settings, header_declared_lengths<Gains>(), header_stored_lengths<Gains>(),
                           HeaderTables<Gains>::kPointers);
    } else {
        return check_gains_settings(settings);
    }
}

/// Fails to compile when a rule of pide/gains_format.hpp is broken; the
/// compiler's "in instantiation of ... [with rule = pide::GainsRule::...;
/// table = pide::GainsTable::...]" names the rule and the table.
template <GainsRule rule, GainsTable table>
constexpr bool header_obeys_contract() {
    static_assert(rule == GainsRule::ok,
                  "pide: the gains header breaks a rule of pide/gains_format.hpp: see 'rule = "
                  "pide::GainsRule::...' (and 'table = pide::GainsTable::...' for a table rule) in the "
                  "instantiation above; pide::gains_rule_message() explains each rule");
    return rule == GainsRule::ok;
}

}  // namespace pide::detail
