// pide/law_coefficients.hpp - the step's coefficient tables from a gains
// header's tables, for both feedback kinds: one builder, run at compile time
// by pide::Controller and pide::OutletController and at run time by
// pide::RuntimeController (C++17, constexpr).
//
//     state feedback   spatial  s_{l,j}  build_spatial_coefficients(J(1,.), spatial_correction)
//                      outlet   o_l      build_outlet_coefficients(G(1,.)/D2, J(1,.), outlet_correction)
//                      input    c_l      input_coefficient(J(.,0)), l = 1..L_i-1
//                      jump     the header's jump_correction (hold_midpoint)
//     outlet feedback  outlet   k_y[l], l = 0..L_y-1;  input  k_u[l], l = 1..L_u-1;  no spatial, no jump
//     both             implicit gain 1 / (1 - c_0), 1 - c_0 = pide::implicit_factor (the contract's)
//
// Each table is ring_coefficient_words(taps) entries in lag order (the jump
// table jump_correction_length()); the builder writes the taps and leaves
// the zero padding as it finds it. make_law_tables() puts the tables, the
// shape and the output stage together into the step's LawTables.
#pragma once

#include <cstddef>

#include "pide/controller_core.hpp"
#include "pide/gains_format.hpp"
#include "pide/law_tables.hpp"

namespace pide {

/// Where build_law_coefficients writes; a null table is skipped.
template <class Scalar>
struct LawCoefficientBuffers {
    Scalar* spatial = nullptr;  ///< [ring_coefficient_words(spatial_tap_count())], lag-major rows of M-1
    Scalar* outlet = nullptr;   ///< [ring_coefficient_words(outlet_tap_count())]
    Scalar* input = nullptr;    ///< [ring_coefficient_words(input_tap_count())], lags 1..
    Scalar* jump = nullptr;     ///< [jump_correction_length()]
};

/// The header's tables (tables[t] = the table of GainsTable t, of table_lengths(s) entries)
/// as the step's coefficients, for the shape law_shape(s).
template <class Scalar, class TableScalar>
constexpr void build_law_coefficients(const GainsSettings& s, const LawShape& shape,
                                      const TableScalar* const (&tables)[kGainsTableCount],
                                      const LawCoefficientBuffers<Scalar>& out) {
    const auto table = [&](GainsTable t) { return tables[static_cast<std::size_t>(t)]; };
    if (s.feedback == Feedback::outlet) {
        if (out.outlet != nullptr)
            for (std::size_t l = 0; l < shape.outlet_tap_count(); ++l)
                out.outlet[l] = static_cast<Scalar>(table(GainsTable::k_y)[l]);
        if (out.input != nullptr)
            for (std::size_t l = 1; l <= shape.input_tap_count(); ++l)
                out.input[l - 1] = static_cast<Scalar>(table(GainsTable::k_u)[l]);
        return;
    }
    if (out.spatial != nullptr)
        build_spatial_coefficients(shape, table(GainsTable::j1), out.spatial, table(GainsTable::spatial_correction));
    if (out.outlet != nullptr)
        build_outlet_coefficients(shape, table(GainsTable::g1), table(GainsTable::j1), out.outlet,
                                  table(GainsTable::outlet_correction));
    if (out.input != nullptr) build_input_coefficients(shape, table(GainsTable::j0), out.input);
    if (out.jump != nullptr)
        for (std::size_t m = 0; m < shape.jump_correction_length(); ++m)
            out.jump[m] = static_cast<Scalar>(table(GainsTable::jump_correction)[m]);
}

/// 1 / (1 - c_0), the factor that solves the implicit lag-0 input term.
template <class Scalar, class TableScalar>
constexpr Scalar implicit_gain(const GainsSettings& s, const LawShape& shape,
                               const TableScalar* const (&tables)[kGainsTableCount]) {
    return static_cast<Scalar>(1.0 / implicit_factor(s, shape, tables));
}

/// The step's coefficients: pointers into the owner's tables (flash or vectors).
template <class Scalar>
struct LawCoefficients {
    const Scalar* spatial = nullptr;  ///< LawCoefficientBuffers::spatial
    const Scalar* outlet = nullptr;   ///< LawCoefficientBuffers::outlet; unread with outlet_sums
    const Scalar* input = nullptr;    ///< LawCoefficientBuffers::input; unread with input_sums
    const Scalar* jump = nullptr;     ///< LawCoefficientBuffers::jump (hold_midpoint)
    Scalar implicit_gain = Scalar(1);
    const ExponentialTables<Scalar>* outlet_sums = nullptr;  ///< history_sums = exponential
    const ExponentialTables<Scalar>* input_sums = nullptr;   ///< history_sums = exponential
};

/// The step's view of a law: the shape's sizes, the coefficients, the output stage and the
/// sensor range of the settings; the outlet jump lag of outlet feedback, or with hold_midpoint
/// the jump ring's lags.
template <class Scalar>
constexpr LawTables<Scalar> make_law_tables(const GainsSettings& s, const LawShape& shape,
                                            const LawCoefficients<Scalar>& c) {
    LawTables<Scalar> t;
    t.spatial_coefficients = c.spatial;
    t.sensor_row_width = shape.spatial.row_width;
    t.sensor_row_count = shape.spatial.history_rows;
    t.outlet_coefficients = c.outlet;
    t.outlet_tap_count = shape.outlet_tap_count();
    t.input_coefficients = c.input;
    t.input_tap_count = shape.input_tap_count();
    t.implicit_gain = c.implicit_gain;
    t.outlet_jump_lag = s.feedback == Feedback::outlet ? s.outlet_jump_lag : 0;
    if (shape.jump_slots > 0) {
        t.outlet_jump_lag = shape.inlet_lag + shape.outlet_jump_history_lag();
        t.inlet_lag = shape.inlet_lag;
        t.jump_stride = shape.jump_stride;
        t.jump_slots = shape.jump_slots;
        t.jump_end_lag = shape.jump_end_lag();
        t.jump_coefficients = c.jump;
    }
    t.output = make_output_stage<Scalar>(s);
    t.sample_range = make_sample_range<Scalar>(s);
    t.outlet_sums = c.outlet_sums;
    t.input_sums = c.input_sums;
    return t;
}

}  // namespace pide
