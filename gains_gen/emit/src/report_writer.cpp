#include "pide/gains/report_writer.hpp"

#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "pide/gains/digest.hpp"
#include "pide/gains/number_format.hpp"
#include "pide/gains/utf8.hpp"
#include "pide/quadrature.hpp"
#include "pide/gains/table_budget.hpp"

namespace pide::gains {

std::string json_string(const std::string& s) {
    std::string text = "\"";
    const auto escape = [&text](unsigned byte) {
        char buffer[7];
        std::snprintf(buffer, sizeof buffer, "\\u%04x", byte);
        text += buffer;
    };
    for (std::size_t i = 0; i < s.size();) {
        const char ch = s[i];
        const auto byte = static_cast<unsigned>(static_cast<unsigned char>(ch));
        const std::size_t length = utf8::sequence_length(s, i);
        if (length > 1) {
            text.append(s, i, length);
            i += length;
            continue;
        }
        if (ch == '"' || ch == '\\') {
            text += '\\';
            text += ch;
        } else if (byte < 0x20 || length == 0) {
            escape(byte);  // a control character, or a byte that is not UTF-8 as U+0080 .. U+00FF
        } else {
            text += ch;
        }
        ++i;
    }
    return text + "\"";
}

namespace {

/// One ring's fit: its segments (lags, block length, poles, error), direct taps and fallbacks.
std::string history_fit_json(const ExponentialFit& fit) {
    std::string segments;
    std::size_t poles = 0;
    for (const FittedSegment& s : fit.segments) {
        poles += s.order();
        segments += (segments.empty() ? "" : ", ") + std::string("{\"first_lag\": ") + std::to_string(s.first_lag) +
                    ", \"taps\": " + std::to_string(s.taps) + ", \"block\": " + std::to_string(s.block) +
                    ", \"poles\": " + std::to_string(s.order()) + ", \"max_error\": " + shortest_decimal(s.max_error) +
                    ", \"cancellation\": " + shortest_decimal(s.cancellation) +
                    ", \"block_growth\": " + shortest_decimal(s.block_growth) + "}";
    }
    std::string fallbacks;
    for (const DirectRun& f : fit.fallbacks)
        fallbacks += (fallbacks.empty() ? "" : ", ") + std::string("{\"first_lag\": ") + std::to_string(f.first_lag) +
                     ", \"taps\": " + std::to_string(f.taps) + ", \"reason\": " + json_string(f.reason) + "}";
    return "{\"poles\": " + std::to_string(poles) + ", \"direct_taps\": " + std::to_string(fit.direct_lags.size()) +
           ", \"max_error\": " + shortest_decimal(fit.max_error) + ", \"segments\": [" + segments +
           "], \"fallbacks\": [" + fallbacks + "]}";
}

/// A JSON object written one "key": value line at a time.
class JsonFields {
public:
    void add(const char* key, const std::string& value) {
        if (any_) text_ += ",\n";
        any_ = true;
        text_.append("  \"").append(key).append("\": ").append(value);
    }
    std::string close() && { return std::move(text_.append("\n}\n")); }

private:
    std::string text_ = "{\n";
    bool any_ = false;
};

// Built by appending (GCC 12 -O3 raises -Wrestrict false positives on "literal" + std::string&&).
std::string pair_or_null(const std::optional<std::pair<double, double>>& range) {
    if (!range) return std::string("null");
    std::string pair = "[";
    pair += shortest_decimal(range->first);
    pair += ", ";
    pair += shortest_decimal(range->second);
    pair += "]";
    return pair;
}

/// c or f as written: {"expression": ...} or {"table": ..., "table_digest": ...}.
std::string plant_function_json(const std::string& text, const std::optional<std::uint64_t>& table_digest) {
    std::string value = "{\"";
    value += table_digest ? "table\": " : "expression\": ";
    value += json_string(text);
    if (table_digest) value += ", \"table_digest\": " + json_string(hex_digest(*table_digest));
    return value + "}";
}

/// The solve: the grid, its error estimate and order, the kernel's size, the time.
void add_solve(JsonFields& fields, const Generated& generated) {
    const auto& solve = generated.solve;
    fields.add("config", json_string(generated.config.source_path));
    fields.add("config_digest", json_string(hex_digest(config_digest(generated.config))));
    fields.add("grid", std::to_string(solve.grid));
    fields.add("relative_error_estimate", shortest_decimal(solve.error_estimate));
    fields.add("observed_order", shortest_decimal(solve.observed_order));
    fields.add("max_abs_kernel", shortest_decimal(solve.max_abs));
    fields.add("solve_seconds", shortest_decimal(solve.seconds));
    fields.add("rank", std::to_string(solve.rank));
    fields.add("reached_tolerance", solve.reached_tolerance ? "true" : "false");
    fields.add("reconstruction_factor", std::to_string(generated.config.reconstruction_factor()));
}

/// The header's tables: their bytes against the budget, and each table's length.
void add_tables(JsonFields& fields, const Generated& generated) {
    const std::size_t scalar_bytes = generated.config.scalar_is_double ? sizeof(double) : sizeof(float);
    std::size_t values = 0;
    std::string sizes;
    for (const pide::GainsTableSpec& spec : pide::kGainsTables) {
        const std::size_t n = generated.table(spec.table).size();
        values += n;
        sizes += (sizes.empty() ? "{" : ", ") + json_string(spec.name) + ": " + std::to_string(n);
    }
    fields.add("table_bytes", std::to_string(values * scalar_bytes));
    fields.add("max_table_bytes", std::to_string(generated.config.max_table_bytes));
    fields.add("table_sizes", sizes + "}");
}

/// The plant and the law's settings, so that the report alone says what was solved.
void add_plant_and_law(JsonFields& fields, const Generated& generated) {
    const Config& config = generated.config;
    std::string plant = "{\"c\": " + plant_function_json(config.c_text, config.c_table_digest);
    plant += ", \"f\": " + plant_function_json(config.f_text, config.f_table_digest);
    plant += ", \"D1_s\": " + shortest_decimal(config.input_delay_s);
    plant += ", \"D2_s\": " + shortest_decimal(config.state_delay_s) + "}";
    fields.add("plant", plant);
    std::string law = "{\"period_s\": " + shortest_decimal(config.period_s);
    law += ", \"sensors\": " + std::to_string(gains_settings(generated).sensor_count);
    law += ", \"finite_time_s\": " + shortest_decimal(1.0 + config.input_delay_s + config.state_delay_s);
    law += ", \"quadrature\": " + json_string(pide::quadrature_name(config.quadrature));
    law += ", \"scalar\": " + json_string(config.scalar_is_double ? "double" : "float");
    law += ", \"namespace\": " + json_string(config.name_space);
    law += ", \"source_correction\": " + std::string(config.source_correction_active() ? "true" : "false");
    law += ", \"output_filter_tau_s\": " + shortest_decimal(config.output_filter_tau_s) + "}";
    fields.add("law", law);
    fields.add("saturation", pair_or_null(config.saturation));
    fields.add("sensor_range", pair_or_null(config.sensor_range));
    fields.add("command_limit", config.command_limit ? shortest_decimal(*config.command_limit) : "null");
}

std::string fir_window_json(const pide::solver::FirWindow& w) {
    return "{\"taps\": " + std::to_string(w.length) + ", \"window_s\": " + shortest_decimal(w.window_s) +
           ", \"bulk_taps\": " + std::to_string(w.bulk) + ", \"dropped_tail\": " + shortest_decimal(w.dropped_tail) +
           ", \"peak\": " + shortest_decimal(w.peak) + "}";
}

/// Outlet feedback: the observer's grids and rank, and the two filters.
void add_outlet_design(JsonFields& fields, const OutletDesign& design, const Config& config) {
    fields.add("observer_grid", std::to_string(design.observer_grid));
    fields.add("gain_grid", std::to_string(design.gain.grid()));
    fields.add("observer_rank", std::to_string(design.observer_rank));
    fields.add("filter_tolerance", shortest_decimal(config.filter_tolerance));
    fields.add("filter_seconds", shortest_decimal(design.seconds));
    fields.add("outlet_filter", fir_window_json(design.y_window));
    fields.add("input_filter", fir_window_json(design.u_window));
    fields.add("outlet_jump_lag", std::to_string(design.outlet_jump_lag));
}

/// The history sums, and with exponential sums each ring's fit.
void add_history_sums(JsonFields& fields, const Generated& generated) {
    fields.add("history_sums", json_string(pide::history_sums_name(gains_settings(generated).history_sums)));
    fields.add("history_sums_setting", json_string(history_sums_setting_name(generated.config.history_sums)));
    if (!generated.history.fitted) return;
    fields.add("history_tolerance", shortest_decimal(generated.config.history_fit_tolerance()));
    fields.add("history_seconds", shortest_decimal(generated.history.seconds));
    fields.add("outlet_history", history_fit_json(generated.history.outlet_fit));
    fields.add("input_history", history_fit_json(generated.history.input_fit));
}

/// ", exponential history sums: P poles in S segments, D direct taps[, R runs left direct]" of
/// both rings, ", history sums as dot products (...)" when auto kept no segment (none fitted, or
/// none cheaper), or "" with
/// direct sums configured.
std::string history_summary(const Generated& generated) {
    if (!generated.history.fitted) return "";
    if (generated.history.outlet.empty()) return ", history sums as dot products (no segment kept, see the report)";
    std::size_t poles = 0, segments = 0, direct = 0, fallbacks = 0;
    for (const ExponentialFit* fit : {&generated.history.outlet_fit, &generated.history.input_fit}) {
        for (const FittedSegment& s : fit->segments) poles += s.order();
        segments += fit->segments.size();
        direct += fit->direct_lags.size();
        fallbacks += fit->fallbacks.size();
    }
    return ", exponential history sums: " + std::to_string(poles) + " poles in " + std::to_string(segments) +
           " segments, " + std::to_string(direct) + " direct taps" +
           (fallbacks == 0 ? std::string() : ", " + std::to_string(fallbacks) + " runs left direct (see the report)");
}

}  // namespace

std::string report_json(const Generated& generated) {
    JsonFields fields;
    add_solve(fields, generated);
    add_tables(fields, generated);
    fields.add("feedback", json_string(pide::feedback_name(generated.config.feedback)));
    add_plant_and_law(fields, generated);
    if (generated.outlet) add_outlet_design(fields, *generated.outlet, generated.config);
    add_history_sums(fields, generated);
    fields.add("taps_per_step", std::to_string(law_shape(generated).tap_count()));
    return std::move(fields).close();
}

std::string generation_summary(const Generated& generated) {
    const TableSizes sizes = table_sizes(generated);
    std::string filters;
    if (generated.outlet) {
        const OutletDesign& design = *generated.outlet;
        filters = "outlet filters k_y " + std::to_string(design.y_window.length) + " + k_u " +
                  std::to_string(design.u_window.length) + " taps (" + three_significant(design.y_window.window_s) +
                  " s + " + three_significant(design.u_window.window_s) + " s), ";
    }
    return "grid " + std::to_string(generated.solve.grid) + ", relative error estimate " +
           shortest_decimal(generated.solve.error_estimate) + ", " + filters + std::to_string(sizes.entries()) +
           " table entries, " + std::to_string(law_shape(generated).tap_count()) + " taps per step, " +
           std::to_string(sizes.bytes()) + " of " + std::to_string(generated.config.max_table_bytes) + " table bytes" +
           history_summary(generated);
}

}  // namespace pide::gains
