// pide/gains_format.hpp - the contract between gains_gen and the firmware:
// what a generated gains header holds, how long each table is, and the rules
// it obeys, stated once (C++17, constexpr; builds for the MCU).
//
// gains_gen writes one header per plant configuration. It includes this file
// and defines, inside the configured namespace (default `pide_gains`):
//
//   format_version                             std::uint32_t, pide::kGainsFormatVersion of the writer
//   generator_version                          const char*, the gains_gen release that wrote it ("0.1.0")
//   config_digest                              std::uint64_t (FNV-1a 64 of the canonical config)
//   using Scalar = float;                      or double (`scalar` key)
//   input_delay_s, state_delay_s, period_s     D1, D2, T [s]
//   sensor_count                               M point sensors y_j = j/(M-1), the last is the outlet
//   quadrature                                 pide::Quadrature
//   output_filter_tau_s                        [s], 0: no output filter
//   saturation_enabled, saturation_lo, _hi     input limits
//   reconstruction_factor                      R (pide::layout::reconstruction_factor)
//   source_correction                          bool, only with R > 1
//   <length_name> and <name> of each table of kGainsTables, in its order:
//       inline constexpr std::size_t <length_name> = n;
//       inline constexpr std::array<Scalar, <length_name>> <name> = {...};
//   struct Gains { ... };                      the same names as static members, for pide::Controller<Gains>
//
// Settings are the header's scalar constants (GainsSettings). Every table
// length follows from one LawShape (pide/law_tables.hpp) made from them:
// table_lengths(shape). check_gains() is the one statement of the rules; the
// compile-time check of pide::Controller and the run-time check of
// pide::RuntimeController both call it.
//
// Raw kernels or finished coefficients? The header carries RAW KERNEL SAMPLES
// (j1, g1, j0) at the nodes of pide/layout.hpp, and the firmware turns them
// into law coefficients (quadrature weights, end corrections, reconstruction
// FIR weights) at compile time. So one header serves a float and a double
// controller, the quadrature stays in code that is tested against closed
// forms, and j1 has (M-1)R + 1 entries where its coefficients would take
// L_s (M-1). The two correction tables are the exception: they are FINISHED
// COEFFICIENTS (added to the spatial and outlet coefficients), because they
// need c and f, which the firmware does not have (gains_gen's
// pide/gains/source_correction.hpp computes them).
//
// Adding a table: one entry in GainsTable and kGainsTables and its length in
// table_lengths() here, its producer in gains_gen (pipeline/src/generate.cpp)
// and its consumer (controller.hpp, runtime_controller.hpp). The writers, the
// table budget and the report iterate kGainsTables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "pide/law_tables.hpp"
#include "pide/layout.hpp"
#include "pide/quadrature.hpp"

namespace pide {

/// Bumped whenever the names, meaning or order of the generated constants change
/// (2: the source-correction tables; 3: generator_version).
inline constexpr std::uint32_t kGainsFormatVersion = 3;

/// The header's scalar constants.
struct GainsSettings {
    std::uint32_t format_version = kGainsFormatVersion;
    double input_delay_s = 0.0;  ///< D1 [s]
    double state_delay_s = 0.0;  ///< D2 [s]
    double period_s = 0.0;       ///< controller sample period T [s]
    std::size_t sensor_count = 0;
    Quadrature quadrature = Quadrature::simpson_alt;
    double output_filter_tau_s = 0.0;  ///< [s], 0: no output filter
    bool saturation_enabled = false;
    double saturation_lo = 0.0;
    double saturation_hi = 0.0;
    std::size_t reconstruction_factor = 1;  ///< R
    bool source_correction = false;
};

enum class GainsTable : std::uint8_t { j1, g1, j0, spatial_correction, outlet_correction };
inline constexpr std::size_t kGainsTableCount = 5;

struct GainsTableSpec {
    GainsTable table;
    const char* name;            ///< the array's name in the header
    const char* length_name;     ///< the name of its length constant
    const char* meaning;         ///< what an entry is
    const char* length_meaning;  ///< what the length is
    bool correction;             ///< a source-term correction table (empty without the correction)
};

/// The tables of a header, in the order the header defines them.
inline constexpr GainsTableSpec kGainsTables[kGainsTableCount] = {
    {GainsTable::j1, "j1", "spatial_node_count", "J(1, y_i), y_i = i/((M-1)R)", "(M-1)R + 1", false},
    {GainsTable::g1, "g1", "outlet_lag_count", "G(1, 1 - lag_m/D2)", "lags 0, T, ... over D2", false},
    {GainsTable::j0, "j0", "input_lag_count", "J(lag_m/D1, 0)", "lags 0, T, ... over D1", false},
    {GainsTable::spatial_correction, "spatial_correction", "spatial_correction_count",
     "added to the spatial coefficients [L_s][M-1] (pide/gains/source_correction.hpp)", "L_s (M-1), or 0", true},
    {GainsTable::outlet_correction, "outlet_correction", "outlet_correction_count",
     "added to the outlet coefficients, lags 0, T, ...", "outlet lags over D2 + dy, or 0", true},
};

/// Entries of each table, indexed by GainsTable.
struct TableLengths {
    std::size_t entries[kGainsTableCount] = {};

    constexpr std::size_t& operator[](GainsTable t) { return entries[static_cast<std::size_t>(t)]; }
    constexpr std::size_t operator[](GainsTable t) const { return entries[static_cast<std::size_t>(t)]; }
    constexpr std::size_t total() const {
        std::size_t sum = 0;
        for (std::size_t n : entries) sum += n;
        return sum;
    }
};

/// The law's shape of a header's settings.
constexpr LawShape law_shape(const GainsSettings& s) {
    return make_law_shape(s.quadrature, s.sensor_count, s.reconstruction_factor, s.period_s, s.input_delay_s,
                          s.state_delay_s, s.source_correction);
}

/// The length of every table for a law shape.
constexpr TableLengths table_lengths(const LawShape& shape) {
    TableLengths n;
    n[GainsTable::j1] = layout::spatial_node_count(shape.spatial.sensor_count, shape.spatial.factor);
    n[GainsTable::g1] = shape.outlet.grid.node_count;
    n[GainsTable::j0] = shape.input.grid.node_count;
    n[GainsTable::spatial_correction] = shape.spatial_correction_length();
    n[GainsTable::outlet_correction] = shape.outlet_correction_length;
    return n;
}

/// The rules of a header. check_gains() returns the first one broken.
enum class GainsRule : std::uint8_t {
    ok,
    format_version_mismatch,        ///< format_version != kGainsFormatVersion: regenerate the header
    sensor_count_below_2,           ///< the law needs a sensor at each end
    delay_or_period_not_positive,   ///< period_s, input_delay_s and state_delay_s must be finite and > 0
    reconstruction_factor_zero,     ///< reconstruction_factor must be >= 1
    source_correction_without_reconstruction,  ///< source_correction needs reconstruction_factor > 1
    input_delay_has_no_lag,         ///< D1 below 1e-9 T: the input history has no past lag
    output_filter_tau_negative,     ///< output_filter_tau_s must be finite and >= 0
    saturation_lo_above_hi,         ///< saturation_lo must not exceed saturation_hi
    declared_length_mismatch,       ///< a length constant differs from table_lengths(law_shape(settings))
    table_length_mismatch,          ///< a table's size differs from its length constant
    table_value_not_finite,         ///< a table entry is NaN or infinite
    implicit_factor_zero,           ///< 1 - c_0 == 0 (c_0 = w_0 T J(0,0)): U_k (1 - c_0) = ... has no solution
};

/// The rule that check_gains() found broken, and the table it concerns (for the length and value rules).
struct GainsCheck {
    GainsRule rule = GainsRule::ok;
    GainsTable table = GainsTable::j1;

    constexpr bool ok() const { return rule == GainsRule::ok; }
};

constexpr const char* gains_rule_message(GainsRule rule) {
    switch (rule) {
    case GainsRule::ok: return "ok";
    case GainsRule::format_version_mismatch:
        return "format_version does not match pide::kGainsFormatVersion; regenerate the header with the matching "
               "gains_gen";
    case GainsRule::sensor_count_below_2: return "sensor_count must be at least 2";
    case GainsRule::delay_or_period_not_positive:
        return "period_s, input_delay_s and state_delay_s must be finite and positive";
    case GainsRule::reconstruction_factor_zero: return "reconstruction_factor must be >= 1";
    case GainsRule::source_correction_without_reconstruction:
        return "source_correction needs reconstruction_factor > 1";
    case GainsRule::input_delay_has_no_lag:
        return "input_delay_s is below 1e-9 period_s: the input history has no lag (the law needs at least one "
               "past input)";
    case GainsRule::output_filter_tau_negative: return "output_filter_tau_s must be finite and >= 0";
    case GainsRule::saturation_lo_above_hi: return "saturation_lo must not exceed saturation_hi";
    case GainsRule::declared_length_mismatch:
        return "a table length constant does not match the law shape of the header's settings";
    case GainsRule::table_length_mismatch: return "a table's size does not match its length constant";
    case GainsRule::table_value_not_finite: return "a table holds a non-finite value";
    case GainsRule::implicit_factor_zero:
        return "1 - c_0 == 0 (c_0 = w_0 T J(0,0), the lag-0 input coefficient, is 1): the implicit input term "
               "U_k (1 - c_0) = ... cannot be solved";
    }
    return "";
}

namespace detail {

constexpr bool finite_positive(double x) { return x > 0.0 && x <= std::numeric_limits<double>::max(); }

template <class TableScalar>
constexpr bool all_finite(const TableScalar* values, std::size_t count) {
    const double largest = static_cast<double>(std::numeric_limits<TableScalar>::max());
    for (std::size_t i = 0; i < count; ++i) {
        const double v = static_cast<double>(values[i]);
        if (!(v >= -largest && v <= largest)) return false;
    }
    return true;
}

}  // namespace detail

/// The settings' own rules (no tables needed).
constexpr GainsCheck check_gains_settings(const GainsSettings& s) {
    auto broken = [](GainsRule rule) { return GainsCheck{rule, GainsTable::j1}; };
    if (s.format_version != kGainsFormatVersion) return broken(GainsRule::format_version_mismatch);
    if (s.sensor_count < 2) return broken(GainsRule::sensor_count_below_2);
    if (!detail::finite_positive(s.period_s) || !detail::finite_positive(s.input_delay_s) ||
        !detail::finite_positive(s.state_delay_s))
        return broken(GainsRule::delay_or_period_not_positive);
    if (s.reconstruction_factor < 1) return broken(GainsRule::reconstruction_factor_zero);
    if (s.source_correction && s.reconstruction_factor < 2)
        return broken(GainsRule::source_correction_without_reconstruction);
    if (law_shape(s).input_tap_count() < 1) return broken(GainsRule::input_delay_has_no_lag);
    if (!(s.output_filter_tau_s >= 0.0 && s.output_filter_tau_s <= std::numeric_limits<double>::max()))
        return broken(GainsRule::output_filter_tau_negative);
    if (s.saturation_enabled && !(s.saturation_lo <= s.saturation_hi)) return broken(GainsRule::saturation_lo_above_hi);
    return GainsCheck{};
}

/// All rules: the settings, each declared length against the shape, each
/// stored table against its declared length, the values of every table
/// (tables[t] holds stored[t] entries), and the implicit input term.
template <class TableScalar>
constexpr GainsCheck check_gains(const GainsSettings& settings, const TableLengths& declared,
                                 const TableLengths& stored, const TableScalar* const (&tables)[kGainsTableCount]) {
    const GainsCheck own = check_gains_settings(settings);
    if (!own.ok()) return own;
    const LawShape shape = law_shape(settings);
    const TableLengths expected = table_lengths(shape);
    for (const GainsTableSpec& spec : kGainsTables)
        if (declared[spec.table] != expected[spec.table]) return GainsCheck{GainsRule::declared_length_mismatch, spec.table};
    for (const GainsTableSpec& spec : kGainsTables)
        if (stored[spec.table] != declared[spec.table]) return GainsCheck{GainsRule::table_length_mismatch, spec.table};
    for (const GainsTableSpec& spec : kGainsTables) {
        const std::size_t t = static_cast<std::size_t>(spec.table);
        if (!detail::all_finite(tables[t], stored[spec.table]))
            return GainsCheck{GainsRule::table_value_not_finite, spec.table};
    }
    if (implicit_input_factor(shape, tables[static_cast<std::size_t>(GainsTable::j0)]) == 0.0)
        return GainsCheck{GainsRule::implicit_factor_zero, GainsTable::j0};
    return GainsCheck{};
}

}  // namespace pide
