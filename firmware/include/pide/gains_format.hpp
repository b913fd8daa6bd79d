// pide/gains_format.hpp - the contract between gains_gen and the firmware:
// what a generated gains header holds, how long each table is, and the rules
// it obeys, stated once (C++17, constexpr; builds for the MCU).
//
// gains_gen writes one header per plant configuration. It includes this file
// and defines, inside the configured namespace (default `pide_gains`):
//
//   format_version                             std::uint32_t, pide::kGainsFormatVersion of the writer
//   generator_version                          const char*, the gains_gen release that wrote it (e.g. "0.2.0")
//   config_digest                              std::uint64_t (FNV-1a 64 of the canonical config)
//   using Scalar = float;                      or double (`scalar` key)
//   input_delay_s, state_delay_s, period_s     D1, D2, T [s]
//   sensor_count                               M point sensors y_j = j/(M-1), the last is the outlet
//   quadrature                                 pide::Quadrature
//   output_filter_tau_s                        [s], 0: no output filter
//   saturation_enabled, saturation_lo, _hi     input limits
//   sensor_range_enabled, sensor_range_lo, _hi plausible samples; others are faults like NaN
//   command_limit_enabled, command_limit       |U_cmd| above it is flagged (kCommandOutOfRange)
//   reconstruction_factor                      R (pide::layout::reconstruction_factor)
//   source_correction                          bool, only with R > 1
//   hold_midpoint                              bool, state feedback: the state terms at t_k + T/2, the
//                                              samples as the means at the held input's jumps
//                                              (hold_midpoint.hpp, jump_history.hpp)
//   feedback                                   pide::Feedback: state (M sensors) or outlet (y = u(1, t) alone)
//   outlet_jump_lag                            N_o = (1 + D1)/T for outlet feedback (the outlet ring holds
//                                              z_k = y_k - (U_{k-N_o} - U_{k-N_o-1})/2), 0 for state feedback
//   <length_name> and <name> of each table of kGainsTables, in its order:
//       inline constexpr std::size_t <length_name> = n;
//       inline constexpr std::array<Scalar, <length_name>> <name> = {...};
//   struct Gains { ... };                      the same names as static members, for pide::Controller<Gains>
//
// Settings are the header's scalar constants (GainsSettings). Every table
// length follows from one LawShape (pide/law_tables.hpp) made from them:
// table_lengths(settings). check_gains() is the one statement of the rules; the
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
// need c, f or the kernels off the table nodes, which the firmware does not
// have (gains_gen's pide/gains/source_correction.hpp and hold_midpoint.hpp
// compute them). They are present when source_correction or hold_midpoint is.
//
// Outlet feedback (feedback = outlet) has no sensors along the plant
// (sensor_count 1, the outlet): its header carries FINISHED FILTER
// COEFFICIENTS k_y and k_u, the impulse responses of the discrete observer
// plus the discrete law (docs/numerics.md section 7), whose lengths the
// generator chooses (outlet_filter_count, input_filter_count); the kernel and
// correction tables are then empty, as k_y and k_u are for state feedback.
// k_y weighs the jump-corrected outlet samples z_k = y_k - (U_{k-N_o} - U_{k-N_o-1})/2,
// the mean of the two sides of the outlet's jump (N_o = outlet_jump_lag = (1 + D1)/T,
// the lag at which an input step reaches the outlet), which the controller forms
// from the sample and its input ring (lags 1..L_u-1, so N_o + 1 <= L_u - 1).
//
// Adding a table: one entry in GainsTable and kGainsTables and its length in
// table_lengths() here, its producer in gains_gen (pipeline/src/generate.cpp)
// and its consumer (controller.hpp, runtime_controller.hpp). The writers, the
// table budget and the report iterate kGainsTables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "pide/exponential_segment.hpp"
#include "pide/law_tables.hpp"
#include "pide/layout.hpp"
#include "pide/quadrature.hpp"

namespace pide {

/// Bumped whenever the names, meaning or order of the generated constants change
/// (the versions: CHANGELOG.md, "Gains header format").
inline constexpr std::uint32_t kGainsFormatVersion = 7;

/// How the outlet and input history sums are evaluated: dot products over the
/// rings, or sums of exponentials by a block recursion (pide/exponential_history.hpp).
enum class HistorySums : std::uint8_t { direct = 0, exponential = 1 };

constexpr const char* history_sums_name(HistorySums h) {
    return h == HistorySums::exponential ? "exponential" : "direct";
}

/// What the controller measures: the M point sensors along the plant (the
/// paper's law), or the outlet y(t) = u(1, t) alone (an observer folded into
/// two FIR filters, docs/numerics.md section 7).
enum class Feedback : std::uint8_t { state = 0, outlet = 1 };

constexpr const char* feedback_name(Feedback feedback) { return feedback == Feedback::outlet ? "outlet" : "state"; }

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
    bool hold_midpoint = false;         ///< state feedback: spatial and outlet terms on the state at t_k + T/2
    bool sensor_range_enabled = false;  ///< samples outside [sensor_range_lo, sensor_range_hi] are faults
    double sensor_range_lo = 0.0;
    double sensor_range_hi = 0.0;
    bool command_limit_enabled = false;  ///< flag a command with |U| > command_limit
    double command_limit = 0.0;
    Feedback feedback = Feedback::state;
    std::size_t outlet_filter_count = 0;  ///< L_y, taps of k_y (outlet feedback; 0 for state feedback)
    std::size_t input_filter_count = 0;   ///< L_u, taps of k_u with the implicit lag 0 (outlet; else 0)
    std::size_t outlet_jump_lag = 0;      ///< N_o = (1 + D1)/T, the jump lag of k_y's z_k (outlet; else 0)
    HistorySums history_sums = HistorySums::direct;
    std::size_t outlet_history_words = 0;  ///< words of the encoded outlet history sums (exponential; else 0)
    std::size_t input_history_words = 0;   ///< words of the encoded input history sums (exponential; else 0)
};

enum class GainsTable : std::uint8_t {
    j1,
    g1,
    j0,
    spatial_correction,
    outlet_correction,
    k_y,
    k_u,
    outlet_history_sums,
    input_history_sums,
    jump_correction
};
inline constexpr std::size_t kGainsTableCount = 10;

/// What a table is: a kernel sampled at the layout's nodes, a finished
/// correction coefficient (state feedback with reconstruction), a finished
/// filter coefficient (outlet feedback), or the exponential-sum form of the
/// outlet or input history coefficients (history_sums = exponential,
/// pide/exponential_history.hpp's encoded form). The groups a header does not use are empty.
enum class TableGroup : std::uint8_t { kernel, correction, filter, history };

struct GainsTableSpec {
    GainsTable table;
    const char* name;            ///< the array's name in the header
    const char* length_name;     ///< the name of its length constant
    const char* meaning;         ///< what an entry is
    const char* length_meaning;  ///< what the length is
    TableGroup group;
};

/// The tables of a header, in the order the header defines them.
inline constexpr GainsTableSpec kGainsTables[kGainsTableCount] = {
    {GainsTable::j1, "j1", "spatial_node_count", "J(1, y_i), y_i = i/((M-1)R)", "(M-1)R + 1, or 0", TableGroup::kernel},
    {GainsTable::g1, "g1", "outlet_lag_count", "G(1, 1 - lag_m/D2)", "lags 0, T, ... over D2, or 0",
     TableGroup::kernel},
    {GainsTable::j0, "j0", "input_lag_count", "J(lag_m/D1, 0)", "lags 0, T, ... over D1, or 0", TableGroup::kernel},
    {GainsTable::spatial_correction, "spatial_correction", "spatial_correction_count",
     "added to the spatial coefficients [L_s][M-1] (source_correction.hpp, hold_midpoint.hpp)", "L_s (M-1), or 0",
     TableGroup::correction},
    {GainsTable::outlet_correction, "outlet_correction", "outlet_correction_count",
     "added to the outlet coefficients, lags 0, T, ...", "outlet lags over D2 + dy (or D2 + T), or 0",
     TableGroup::correction},
    {GainsTable::k_y, "k_y", "outlet_filter_count", "k_y[l], the weight of y(t - l T) (outlet feedback)", "L_y, or 0",
     TableGroup::filter},
    {GainsTable::k_u, "k_u", "input_filter_count",
     "k_u[l], the weight of U(t - l T); k_u[0] is the implicit lag-0 term (outlet feedback)", "L_u, or 0",
     TableGroup::filter},
    {GainsTable::outlet_history_sums, "outlet_history_sums", "outlet_history_words",
     "the outlet ring's coefficients as exponential sums per segment (pide/exponential_history.hpp)",
     "encoded words, or 0", TableGroup::history},
    {GainsTable::input_history_sums, "input_history_sums", "input_history_words",
     "the input ring's coefficients as exponential sums per segment (pide/exponential_history.hpp)",
     "encoded words, or 0", TableGroup::history},
    {GainsTable::jump_correction, "jump_correction", "jump_correction_count",
     "weights of the inlet's half jumps at jump lags (1 + D2)/T + m: the outlet samples' one-sided values "
     "at the ends of the source windows (hold_midpoint.hpp, jump_history.hpp)",
     "R with hold_midpoint, or 0", TableGroup::correction},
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

/// The law's shape of a header's settings. Outlet feedback is the same step
/// with no sensor rows: the outlet ring holds y over lags 0..L_y-1 (k_y), the
/// input ring U over lags 1..L_u-1 (k_u), and k_u[0] is the implicit term.
constexpr LawShape law_shape(const GainsSettings& s) {
    if (s.feedback == Feedback::outlet) {
        LawShape shape;
        shape.spatial.rule = s.quadrature;
        shape.spatial.sensor_count = 1;
        shape.spatial.row_width = 0;
        shape.spatial.history_rows = 1;
        shape.outlet.rule = s.quadrature;
        shape.outlet.history_length = s.outlet_filter_count;
        shape.input.rule = s.quadrature;
        shape.input.history_length = s.input_filter_count;
        shape.period_s = s.period_s;
        shape.state_delay_s = s.state_delay_s;
        return shape;
    }
    LawShapeSpec spec;
    spec.rule = s.quadrature;
    spec.sensor_count = s.sensor_count;
    spec.reconstruction_factor = s.reconstruction_factor;
    spec.period_s = s.period_s;
    spec.input_delay_s = s.input_delay_s;
    spec.state_delay_s = s.state_delay_s;
    spec.source_correction = s.source_correction;
    spec.hold_midpoint = s.hold_midpoint;
    return make_law_shape(spec);
}

/// The length of every table for a header's settings (the tables of the
/// other feedback kind are empty).
constexpr TableLengths table_lengths(const GainsSettings& s) {
    TableLengths n;
    n[GainsTable::outlet_history_sums] = s.outlet_history_words;
    n[GainsTable::input_history_sums] = s.input_history_words;
    if (s.feedback == Feedback::outlet) {
        n[GainsTable::k_y] = s.outlet_filter_count;
        n[GainsTable::k_u] = s.input_filter_count;
        return n;
    }
    const LawShape shape = law_shape(s);
    n[GainsTable::j1] = layout::spatial_node_count(shape.spatial.sensor_count, shape.spatial.factor);
    n[GainsTable::g1] = shape.outlet.grid.node_count;
    n[GainsTable::j0] = shape.input.grid.node_count;
    n[GainsTable::spatial_correction] = shape.spatial_correction_length();
    n[GainsTable::outlet_correction] = shape.outlet_correction_length;
    n[GainsTable::jump_correction] = shape.jump_correction_length();
    return n;
}

/// The rules of a header. check_gains() returns the first one broken.
enum class GainsRule : std::uint8_t {
    ok,
    format_version_mismatch,       ///< format_version != kGainsFormatVersion: regenerate the header
    feedback_unknown,              ///< feedback is neither state nor outlet
    sensor_count_invalid,          ///< state feedback needs >= 2 sensors (one at each end), outlet feedback 1
    outlet_settings_invalid,       ///< outlet feedback: reconstruction_factor 1, no source_correction or hold_midpoint
    filter_length_invalid,         ///< outlet feedback: L_y >= 1 and L_u >= 2; state feedback: both 0
    outlet_jump_lag_invalid,       ///< outlet feedback: N_o = (1 + D1)/T and N_o + 1 <= L_u - 1; state feedback: 0
    delay_or_period_not_positive,  ///< period_s, input_delay_s and state_delay_s must be finite and > 0
    reconstruction_factor_zero,    ///< reconstruction_factor must be >= 1
    source_correction_without_reconstruction,  ///< source_correction needs reconstruction_factor > 1
    hold_midpoint_off_grid,                    ///< hold_midpoint needs D1 = N T, D2 = L T (L >= 2) and dy = R T
    input_delay_has_no_lag,                    ///< D1 below 1e-9 T: the input history has no past lag
    output_filter_tau_negative,                ///< output_filter_tau_s must be finite and >= 0
    saturation_lo_above_hi,                    ///< saturation_lo must not exceed saturation_hi
    sensor_range_invalid,                      ///< sensor_range_lo < sensor_range_hi, both finite
    command_limit_invalid,                     ///< command_limit must be finite and > 0
    declared_length_mismatch,                  ///< a length constant differs from table_lengths(settings)
    table_length_mismatch,                     ///< a table's size differs from its length constant
    table_value_not_finite,                    ///< a table entry is NaN or infinite
    implicit_factor_zero,  ///< 1 - c_0 == 0 (c_0 = w_0 T J(0,0)): U_k (1 - c_0) = ... has no solution
    history_sums_invalid,  ///< history_sums unknown, or its tables do not decode for the rings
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
    case GainsRule::feedback_unknown: return "feedback must be state or outlet";
    case GainsRule::sensor_count_invalid:
        return "sensor_count must be at least 2 for state feedback and 1 (the outlet) for outlet feedback";
    case GainsRule::outlet_settings_invalid:
        return "outlet feedback has no sensors along the plant: reconstruction_factor must be 1 and "
               "source_correction and hold_midpoint false";
    case GainsRule::filter_length_invalid:
        return "outlet feedback needs outlet_filter_count >= 1 and input_filter_count >= 2 (a past input); state "
               "feedback has both 0";
    case GainsRule::outlet_jump_lag_invalid:
        return "outlet feedback needs outlet_jump_lag = (1 + input_delay_s)/period_s with outlet_jump_lag + 1 < "
               "input_filter_count (the input ring holds the lags of the outlet's jump); state feedback has 0";
    case GainsRule::delay_or_period_not_positive:
        return "period_s, input_delay_s and state_delay_s must be finite and positive";
    case GainsRule::reconstruction_factor_zero: return "reconstruction_factor must be >= 1";
    case GainsRule::source_correction_without_reconstruction:
        return "source_correction needs reconstruction_factor > 1";
    case GainsRule::hold_midpoint_off_grid:
        return "hold_midpoint needs input_delay_s and state_delay_s whole multiples of period_s (the state delay at "
               "least 2 periods) and the sensor spacing 1/(sensor_count - 1) = reconstruction_factor periods";
    case GainsRule::input_delay_has_no_lag:
        return "input_delay_s is below 1e-9 period_s: the input history has no lag (the law needs at least one "
               "past input)";
    case GainsRule::output_filter_tau_negative: return "output_filter_tau_s must be finite and >= 0";
    case GainsRule::saturation_lo_above_hi: return "saturation_lo must not exceed saturation_hi";
    case GainsRule::sensor_range_invalid: return "sensor_range needs finite sensor_range_lo < sensor_range_hi";
    case GainsRule::command_limit_invalid: return "command_limit must be finite and > 0";
    case GainsRule::declared_length_mismatch:
        return "a table length constant does not match the law shape of the header's settings";
    case GainsRule::table_length_mismatch: return "a table's size does not match its length constant";
    case GainsRule::table_value_not_finite: return "a table holds a non-finite value";
    case GainsRule::history_sums_invalid:
        return "history_sums must be direct (both history-sum tables empty) or exponential (each table a valid "
               "encoding whose segments and direct lags lie inside its ring, pide/exponential_history.hpp)";
    case GainsRule::implicit_factor_zero:
        return "1 - c_0 == 0 (c_0 = w_0 T J(0,0), the lag-0 input coefficient, is 1): the implicit input term "
               "U_k (1 - c_0) = ... cannot be solved";
    }
    return "";
}

namespace detail {

constexpr bool finite_positive(double x) { return x > 0.0 && x <= std::numeric_limits<double>::max(); }

/// Outlet feedback: N_o T = 1 + D1 (to 1e-9 relative) and lags N_o, N_o + 1 in the input ring (1..L_u-1).
constexpr bool outlet_jump_lag_fits(const GainsSettings& s) {
    const double travel_s = 1.0 + s.input_delay_s;
    const double lag_s = static_cast<double>(s.outlet_jump_lag) * s.period_s;
    const double off = lag_s > travel_s ? lag_s - travel_s : travel_s - lag_s;
    return s.outlet_jump_lag >= 1 && s.outlet_jump_lag + 2 <= s.input_filter_count && off <= 1e-9 * travel_s;
}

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

/// 1 - c_0, the factor of U_k in the law (0: the implicit term has no solution): c_0 is the
/// lag-0 input coefficient from J(., 0) (state feedback, input_coefficient) or k_u[0] (outlet).
template <class TableScalar>
constexpr double implicit_factor(const GainsSettings& settings, const LawShape& shape,
                                 const TableScalar* const (&tables)[kGainsTableCount]) {
    if (settings.feedback == Feedback::outlet)
        return 1.0 - static_cast<double>(tables[static_cast<std::size_t>(GainsTable::k_u)][0]);
    return 1.0 - input_coefficient(shape, tables[static_cast<std::size_t>(GainsTable::j0)], 0);
}

/// The settings' own rules (no tables needed).
constexpr GainsCheck check_gains_settings(const GainsSettings& s) {
    auto broken = [](GainsRule rule) { return GainsCheck{rule, GainsTable::j1}; };
    if (s.format_version != kGainsFormatVersion) return broken(GainsRule::format_version_mismatch);
    if (s.feedback != Feedback::state && s.feedback != Feedback::outlet) return broken(GainsRule::feedback_unknown);
    const bool outlet = s.feedback == Feedback::outlet;
    if (outlet ? s.sensor_count != 1 : s.sensor_count < 2) return broken(GainsRule::sensor_count_invalid);
    if (!detail::finite_positive(s.period_s) || !detail::finite_positive(s.input_delay_s) ||
        !detail::finite_positive(s.state_delay_s))
        return broken(GainsRule::delay_or_period_not_positive);
    if (s.reconstruction_factor < 1) return broken(GainsRule::reconstruction_factor_zero);
    if (outlet && (s.reconstruction_factor != 1 || s.source_correction || s.hold_midpoint))
        return broken(GainsRule::outlet_settings_invalid);
    if (outlet ? s.outlet_filter_count < 1 || s.input_filter_count < 2
               : s.outlet_filter_count != 0 || s.input_filter_count != 0)
        return broken(GainsRule::filter_length_invalid);
    if (outlet ? !detail::outlet_jump_lag_fits(s) : s.outlet_jump_lag != 0)
        return broken(GainsRule::outlet_jump_lag_invalid);
    if (s.source_correction && s.reconstruction_factor < 2)
        return broken(GainsRule::source_correction_without_reconstruction);
    if (s.hold_midpoint &&
        !hold_midpoint_fits(s.sensor_count, s.reconstruction_factor, s.period_s, s.input_delay_s, s.state_delay_s))
        return broken(GainsRule::hold_midpoint_off_grid);
    if (law_shape(s).input_tap_count() < 1) return broken(GainsRule::input_delay_has_no_lag);
    if (!(s.output_filter_tau_s >= 0.0 && s.output_filter_tau_s <= std::numeric_limits<double>::max()))
        return broken(GainsRule::output_filter_tau_negative);
    if (s.saturation_enabled && !(s.saturation_lo <= s.saturation_hi)) return broken(GainsRule::saturation_lo_above_hi);
    constexpr double largest = std::numeric_limits<double>::max();
    if (s.sensor_range_enabled &&
        !(s.sensor_range_lo < s.sensor_range_hi && s.sensor_range_lo >= -largest && s.sensor_range_hi <= largest))
        return broken(GainsRule::sensor_range_invalid);
    if (s.command_limit_enabled && !detail::finite_positive(s.command_limit))
        return broken(GainsRule::command_limit_invalid);
    if (s.history_sums == HistorySums::direct ? s.outlet_history_words != 0 || s.input_history_words != 0
                                              : s.history_sums != HistorySums::exponential)
        return broken(GainsRule::history_sums_invalid);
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
    const TableLengths expected = table_lengths(settings);
    for (const GainsTableSpec& spec : kGainsTables)
        if (declared[spec.table] != expected[spec.table])
            return GainsCheck{GainsRule::declared_length_mismatch, spec.table};
    for (const GainsTableSpec& spec : kGainsTables)
        if (stored[spec.table] != declared[spec.table]) return GainsCheck{GainsRule::table_length_mismatch, spec.table};
    for (const GainsTableSpec& spec : kGainsTables) {
        const std::size_t t = static_cast<std::size_t>(spec.table);
        if (!detail::all_finite(tables[t], stored[spec.table]))
            return GainsCheck{GainsRule::table_value_not_finite, spec.table};
    }
    if (settings.history_sums == HistorySums::exponential) {
        const GainsTable rings[2] = {GainsTable::outlet_history_sums, GainsTable::input_history_sums};
        const std::size_t entries[2] = {shape.outlet_tap_count(), shape.input_tap_count()};
        for (std::size_t r = 0; r < 2; ++r) {
            const std::size_t t = static_cast<std::size_t>(rings[r]);
            if (!encoded_history_counts(tables[t], stored[rings[r]], entries[r]).valid)
                return GainsCheck{GainsRule::history_sums_invalid, rings[r]};
        }
    }
    if (implicit_factor(settings, shape, tables) == 0.0)
        return GainsCheck{GainsRule::implicit_factor_zero,
                          settings.feedback == Feedback::outlet ? GainsTable::k_u : GainsTable::j0};
    return GainsCheck{};
}

}  // namespace pide
