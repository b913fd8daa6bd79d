// The contract of pide/gains_format.hpp: every rule of check_gains() is
// reported when (and only when) it is broken, the table lengths follow the
// layout's own definitions, and a header written by gains_gen obeys it.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "pide/gains_format.hpp"
#include "pide/gains_header.hpp"
#include "pide_test_case_i.hpp"

namespace {

pide::GainsSettings valid_settings() {
    pide::GainsSettings s;
    s.input_delay_s = 0.1;
    s.state_delay_s = 0.25;
    s.period_s = 0.01;
    s.sensor_count = 5;
    s.quadrature = pide::Quadrature::trapezoid;
    s.reconstruction_factor = pide::layout::reconstruction_factor(5, 0.01, true);
    s.source_correction = true;
    return s;
}

/// Tables of the settings' own lengths, filled with a small constant.
struct Tables {
    pide::TableLengths lengths;
    std::vector<double> values[pide::kGainsTableCount];
    const double* pointers[pide::kGainsTableCount] = {};

    explicit Tables(const pide::GainsSettings& s) : lengths(pide::table_lengths(s)) {
        for (std::size_t t = 0; t < pide::kGainsTableCount; ++t) {
            values[t].assign(lengths.entries[t], 0.25);
            pointers[t] = values[t].data();
        }
    }
    pide::GainsCheck check(const pide::GainsSettings& s) const {
        return pide::check_gains(s, lengths, lengths, pointers);
    }
};

}  // namespace

TEST_CASE("contract: table lengths are those of pide::layout and the law shape") {
    const pide::GainsSettings s = valid_settings();
    const pide::LawShape shape = pide::law_shape(s);
    const pide::TableLengths n = pide::table_lengths(s);
    CHECK(s.reconstruction_factor == 25);  // dy = 0.25 over T = 0.01
    CHECK(n[pide::GainsTable::j1] == 4 * 25 + 1);
    CHECK(n[pide::GainsTable::g1] == 26);  // lags 0, T, ..., 25 T = D2
    CHECK(n[pide::GainsTable::j0] == 11);
    CHECK(n[pide::GainsTable::spatial_correction] == shape.spatial.history_rows * 4);
    CHECK(n[pide::GainsTable::outlet_correction] > 26);  // lags over D2 + dy
    CHECK(n.total() ==
          101 + 26 + 11 + n[pide::GainsTable::spatial_correction] + n[pide::GainsTable::outlet_correction]);
    for (std::size_t t = 0; t < pide::kGainsTableCount; ++t)
        CHECK(static_cast<std::size_t>(pide::kGainsTables[t].table) == t);
}

TEST_CASE("contract: each rule is reported when it is broken") {
    using pide::GainsRule;
    const pide::GainsSettings good = valid_settings();
    CHECK(Tables(good).check(good).ok());

    auto broken_setting = [&](auto&& breaking) {
        pide::GainsSettings s = good;
        breaking(s);
        return pide::check_gains_settings(s).rule;
    };
    CHECK(broken_setting([](auto& s) { s.format_version = 1; }) == GainsRule::format_version_mismatch);
    CHECK(broken_setting([](auto& s) { s.sensor_count = 1; }) == GainsRule::sensor_count_invalid);
    CHECK(broken_setting([](auto& s) { s.feedback = static_cast<pide::Feedback>(7); }) == GainsRule::feedback_unknown);
    CHECK(broken_setting([](auto& s) { s.outlet_filter_count = 3; }) == GainsRule::filter_length_invalid);
    CHECK(broken_setting([](auto& s) { s.outlet_jump_lag = 110; }) == GainsRule::outlet_jump_lag_invalid);
    CHECK(broken_setting([](auto& s) { s.period_s = 0.0; }) == GainsRule::delay_or_period_not_positive);
    CHECK(broken_setting([](auto& s) { s.state_delay_s = std::numeric_limits<double>::infinity(); }) ==
          GainsRule::delay_or_period_not_positive);
    CHECK(broken_setting([](auto& s) { s.input_delay_s = std::nan(""); }) == GainsRule::delay_or_period_not_positive);
    CHECK(broken_setting([](auto& s) { s.reconstruction_factor = 0; }) == GainsRule::reconstruction_factor_zero);
    CHECK(broken_setting([](auto& s) { s.reconstruction_factor = 1; }) ==
          GainsRule::source_correction_without_reconstruction);
    CHECK(broken_setting([](auto& s) { s.input_delay_s = 1e-14; }) == GainsRule::input_delay_has_no_lag);
    CHECK(broken_setting([](auto& s) { s.output_filter_tau_s = -1e-3; }) == GainsRule::output_filter_tau_negative);
    CHECK(broken_setting([](auto& s) {
              s.saturation_enabled = true;
              s.saturation_lo = 1.0;
              s.saturation_hi = -1.0;
          }) == GainsRule::saturation_lo_above_hi);

    for (const pide::GainsTableSpec& spec : pide::kGainsTables) {
        CAPTURE(spec.name);
        // Filters: empty for state feedback (below); history sums: empty for direct sums (below).
        if (spec.group == pide::TableGroup::filter || spec.group == pide::TableGroup::history) continue;
        // The jump correction: with hold_midpoint only (D1, D2 and dy whole multiples of T here).
        pide::GainsSettings with_table = good;
        with_table.hold_midpoint = spec.table == pide::GainsTable::jump_correction;
        Tables tables(with_table);
        REQUIRE(tables.lengths[spec.table] > 0);
        pide::TableLengths declared = tables.lengths;
        declared[spec.table] += 1;
        const pide::GainsCheck declared_check =
            pide::check_gains(with_table, declared, tables.lengths, tables.pointers);
        CHECK(declared_check.rule == GainsRule::declared_length_mismatch);
        CHECK(declared_check.table == spec.table);
        pide::TableLengths stored = tables.lengths;
        stored[spec.table] -= 1;
        const pide::GainsCheck stored_check = pide::check_gains(with_table, tables.lengths, stored, tables.pointers);
        CHECK(stored_check.rule == GainsRule::table_length_mismatch);
        CHECK(stored_check.table == spec.table);
        tables.values[static_cast<std::size_t>(spec.table)].back() = std::numeric_limits<double>::quiet_NaN();
        const pide::GainsCheck value_check = tables.check(with_table);
        CHECK(value_check.rule == GainsRule::table_value_not_finite);
        CHECK(value_check.table == spec.table);
    }

    // Trapezoid, D1 = 2T: c_0 = (1/2) T J(0,0) is 1 at J(0,0) = 2/T.
    Tables singular(good);
    pide::GainsSettings s = good;
    s.input_delay_s = 2 * s.period_s;
    singular = Tables(s);
    singular.values[static_cast<std::size_t>(pide::GainsTable::j0)][0] = 2.0 / s.period_s;
    CHECK(singular.check(s).rule == GainsRule::implicit_factor_zero);
    singular.values[static_cast<std::size_t>(pide::GainsTable::j0)][0] = 1.9 / s.period_s;
    CHECK(singular.check(s).ok());

    // History sums: direct has both tables empty; exponential needs a valid encoding per ring.
    CHECK(broken_setting([](auto& h) { h.outlet_history_words = 2; }) == GainsRule::history_sums_invalid);
    CHECK(broken_setting([](auto& h) { h.history_sums = static_cast<pide::HistorySums>(5); }) ==
          GainsRule::history_sums_invalid);
    {
        pide::GainsSettings e = good;
        e.history_sums = pide::HistorySums::exponential;
        e.outlet_history_words = 3;  // [0 segments, 1 direct tap, lag 0]
        e.input_history_words = 2;   // [0 segments, 0 direct taps]
        Tables t(e);
        t.values[static_cast<std::size_t>(pide::GainsTable::outlet_history_sums)] = {0.0, 1.0, 0.0};
        t.values[static_cast<std::size_t>(pide::GainsTable::input_history_sums)] = {0.0, 0.0};
        for (std::size_t i = 0; i < pide::kGainsTableCount; ++i) t.pointers[i] = t.values[i].data();
        CHECK(t.check(e).ok());
        // A direct lag past the ring (the outlet ring has outlet_tap_count entries).
        t.values[static_cast<std::size_t>(pide::GainsTable::outlet_history_sums)][2] =
            static_cast<double>(pide::law_shape(e).outlet_tap_count());
        const pide::GainsCheck past = t.check(e);
        CHECK(past.rule == GainsRule::history_sums_invalid);
        CHECK(past.table == pide::GainsTable::outlet_history_sums);
        // A segment that breaks its rules (W = B: no whole block).
        e.outlet_history_words = 2 + 5 + 2;
        Tables u(e);
        u.values[static_cast<std::size_t>(pide::GainsTable::outlet_history_sums)] = {1.0, 0.0, 1.0,  4.0, 4.0,
                                                                                     1.0, 0.0, 0.99, 0.1};
        u.values[static_cast<std::size_t>(pide::GainsTable::input_history_sums)] = {0.0, 0.0};
        for (std::size_t i = 0; i < pide::kGainsTableCount; ++i) u.pointers[i] = u.values[i].data();
        CHECK(u.check(e).rule == GainsRule::history_sums_invalid);
        u.values[static_cast<std::size_t>(pide::GainsTable::outlet_history_sums)][4] = 2.0;  // B = 2 < W = 4
        CHECK(u.check(e).ok());
    }

    for (GainsRule rule = GainsRule::ok; rule <= GainsRule::history_sums_invalid;
         rule = static_cast<GainsRule>(static_cast<int>(rule) + 1))
        CHECK(std::strlen(pide::gains_rule_message(rule)) > 1);
}

TEST_CASE("contract: outlet feedback has only the two filters, and its own rules") {
    using pide::GainsRule;
    pide::GainsSettings s = valid_settings();
    s.feedback = pide::Feedback::outlet;
    s.sensor_count = 1;
    s.reconstruction_factor = 1;
    s.source_correction = false;
    s.period_s = 0.25;
    s.input_delay_s = 0.25;
    s.outlet_jump_lag = 5;  // (1 + D1)/T
    s.outlet_filter_count = 9;
    s.input_filter_count = 7;
    const pide::TableLengths n = pide::table_lengths(s);
    CHECK(n.total() == 16);
    CHECK(n[pide::GainsTable::k_y] == 9);
    CHECK(n[pide::GainsTable::k_u] == 7);
    const pide::LawShape shape = pide::law_shape(s);
    CHECK(shape.spatial_tap_count() == 0);
    CHECK(shape.outlet_tap_count() == 9);
    CHECK(shape.input_tap_count() == 6);  // lags 1..6 (N_o + 1 = 6 the last); k_u[0] is the implicit term
    Tables tables(s);
    CHECK(tables.check(s).ok());
    tables.values[static_cast<std::size_t>(pide::GainsTable::k_u)][0] = 1.0;
    const pide::GainsCheck singular = tables.check(s);
    CHECK(singular.rule == GainsRule::implicit_factor_zero);
    CHECK(singular.table == pide::GainsTable::k_u);

    auto broken = [&](auto&& breaking) {
        pide::GainsSettings b = s;
        breaking(b);
        return pide::check_gains_settings(b).rule;
    };
    CHECK(broken([](auto& b) { b.sensor_count = 2; }) == GainsRule::sensor_count_invalid);
    CHECK(broken([](auto& b) { b.reconstruction_factor = 2; }) == GainsRule::outlet_settings_invalid);
    CHECK(broken([](auto& b) { b.source_correction = true; }) == GainsRule::outlet_settings_invalid);
    CHECK(broken([](auto& b) { b.outlet_filter_count = 0; }) == GainsRule::filter_length_invalid);
    CHECK(broken([](auto& b) { b.input_filter_count = 1; }) == GainsRule::filter_length_invalid);
    // The jump lag: N_o T = 1 + D1, lags N_o and N_o + 1 in the input ring (1..L_u-1).
    CHECK(broken([](auto& b) { b.outlet_jump_lag = 0; }) == GainsRule::outlet_jump_lag_invalid);
    CHECK(broken([](auto& b) { b.outlet_jump_lag = 4; }) == GainsRule::outlet_jump_lag_invalid);
    CHECK(broken([](auto& b) { b.input_filter_count = 6; }) == GainsRule::outlet_jump_lag_invalid);
    CHECK(broken([](auto& b) {
              b.period_s = 0.125;
              b.outlet_jump_lag = 10;
          }) == GainsRule::outlet_jump_lag_invalid);  // M T right, but lags 10, 11 past the ring
    CHECK(broken([](auto& b) {
              b.period_s = 0.125;
              b.outlet_jump_lag = 10;
              b.input_filter_count = 12;
          }) == GainsRule::ok);
}

TEST_CASE("contract: the paper's case (i) header written by gains_gen obeys it") {
    using G = pide_case_i::Gains;
    constexpr pide::GainsCheck at_compile_time = pide::detail::check_header<G>();
    CHECK(at_compile_time.ok());
    const pide::GainsSettings s = pide::detail::header_settings<G>();
    CHECK(s.feedback == pide::Feedback::state);
    const pide::TableLengths stored = pide::detail::header_stored_lengths<G>();
    CHECK(stored.entries[0] == G::j1.size());
    const float* const tables[pide::kGainsTableCount] = {G::j1.data(),
                                                         G::g1.data(),
                                                         G::j0.data(),
                                                         G::spatial_correction.data(),
                                                         G::outlet_correction.data(),
                                                         G::k_y.data(),
                                                         G::k_u.data(),
                                                         G::outlet_history_sums.data(),
                                                         G::input_history_sums.data(),
                                                         G::jump_correction.data()};
    CHECK(pide::check_gains(s, stored, stored, tables).ok());
    // 1001 + 2001 + 1001 + 1000 + 2010 + 10: the paper's case (i) at T = 1 ms, plus the history sums
    CHECK(stored.total() == 7023 + G::outlet_history_words + G::input_history_words);
    CHECK(s.history_sums == pide::HistorySums::exponential);  // what the default, auto, chooses at T = 1 ms
}
