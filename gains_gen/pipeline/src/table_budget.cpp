#include "pide/gains/table_budget.hpp"

#include <string>

#include "pide/gains/generate.hpp"
#include "pide/gains/number_format.hpp"

namespace pide::gains {

namespace {

/// An upper bound of entries() in double: R <= dy/T + 1, L_s <= dy/T + 2,
/// node_count <= D/T + 2, L_c <= (D2 + dy)/T + 2.
double entry_bound(const Config& config) {
    const double gaps = static_cast<double>(config.sensor_count - 1);
    const double gap_periods = 1.0 / (gaps * config.period_s);
    return gaps * (3.0 + 2.0 * gap_periods) + config.input_delay_s / config.period_s +
           2.0 * config.state_delay_s / config.period_s + gap_periods + 8.0;
}

std::string site_of(const Config& config, const std::string& key) {
    const auto site = config.key_sites.find(key);
    if (site == config.key_sites.end()) return key;
    return key + " = " + site->second.value + " (line " + std::to_string(site->second.line) + ")";
}

std::string budget_text(const Config& config) {
    const std::string budget = "max_table_bytes = " + std::to_string(config.max_table_bytes);
    const auto site = config.key_sites.find("max_table_bytes");
    if (site == config.key_sites.end()) return "the default " + budget;
    return budget + " (line " + std::to_string(site->second.line) + ")";
}

std::size_t scalar_bytes(const Config& config) { return config.scalar_is_double ? sizeof(double) : sizeof(float); }

/// The filter lengths with k_y, k_u at the bounds' minimum (bulk) or maximum (horizon).
TableSizes outlet_sizes(const Config& config, bool largest) {
    pide::solver::FirOptions options;
    options.tail_tolerance = config.filter_tolerance;
    const pide::solver::FirLengthBounds bounds =
        pide::solver::outlet_fir_length_bounds(config.period_s, config.input_delay_s, config.state_delay_s, options);
    TableSizes sizes;
    sizes.lengths[pide::GainsTable::k_y] = largest ? bounds.y_max : bounds.y_min;
    sizes.lengths[pide::GainsTable::k_u] = largest ? bounds.u_max : bounds.u_min;
    sizes.scalar_bytes = scalar_bytes(config);
    sizes.exact = false;
    return sizes;
}

/// Outlet: an upper bound of y_max + u_max in double. The filters' bulk spans 1 + D2 (k_y) and
/// 2 + D1 + T (k_u, in the jump-corrected outlet coordinates z of pide/outlet_controller.hpp),
/// each computed horizon_extra_s further; the bound also covers the 2 + D1 + D2 that k_u spans
/// on the raw outlet y (pide::solver::outlet_fir_length_bounds).
double outlet_entry_bound(const Config& config) {
    const double extra_s = pide::solver::FirOptions{}.horizon_extra_s;
    return (3.0 + config.input_delay_s + 2.0 * config.state_delay_s + 2.0 * extra_s) / config.period_s + 4.0;
}

std::string filter_text(const TableSizes& sizes) {
    return "k_y " + std::to_string(sizes.lengths[pide::GainsTable::k_y]) + " and k_u " +
           std::to_string(sizes.lengths[pide::GainsTable::k_u]) + " taps";
}

}  // namespace

std::optional<TableSizes> table_sizes(const Config& config) {
    if (config.feedback == pide::Feedback::outlet) {
        if (!(outlet_entry_bound(config) <= kCountableEntries)) return std::nullopt;
        return outlet_sizes(config, true);
    }
    if (!(entry_bound(config) <= kCountableEntries)) return std::nullopt;
    TableSizes sizes;
    sizes.lengths = pide::table_lengths(gains_settings(config));
    sizes.scalar_bytes = scalar_bytes(config);
    return sizes;
}

TableSizes table_sizes(const Generated& generated) {
    TableSizes sizes;
    sizes.lengths = pide::table_lengths(gains_settings(generated));
    sizes.scalar_bytes = scalar_bytes(generated.config);
    return sizes;
}

void check_table_budget(const Generated& generated) {
    const Config& config = generated.config;
    if (config.feedback != pide::Feedback::outlet) return;
    const TableSizes sizes = table_sizes(generated);
    if (sizes.bytes() <= config.max_table_bytes) return;
    const TableSizes bulk = outlet_sizes(config, false);
    const bool tolerance_set = config.key_sites.count("filter_tolerance") != 0;
    throw key_error(config, tolerance_set ? "filter_tolerance" : "period",
                    "the outlet filters take " + std::to_string(sizes.bytes()) + " bytes (" + filter_text(sizes) +
                        " of " + (config.scalar_is_double ? "double" : "float") +
                        ", cut at filter_tolerance = " + shortest_decimal(config.filter_tolerance) + "), more than " +
                        budget_text(config) + "; their bulk alone takes " + std::to_string(bulk.bytes()) + " bytes (" +
                        filter_text(bulk) + "): raise filter_tolerance, use a longer period, or raise max_table_bytes");
}

void check_table_budget(const Config& config) {
    if (config.feedback == pide::Feedback::outlet) {
        if (outlet_entry_bound(config) <= kCountableEntries) {
            const TableSizes bulk = outlet_sizes(config, false);
            if (bulk.bytes() <= config.max_table_bytes) return;
            throw key_error(config, "period",
                            "the outlet filters would take at least " + std::to_string(bulk.bytes()) + " bytes (" +
                                filter_text(bulk) + " of " + (config.scalar_is_double ? "double" : "float") +
                                ": their bulk, 1 + D2 and 2 + D1 + T long), more than " + budget_text(config) +
                                "; their lengths follow from period, " + site_of(config, "D1") + ", " +
                                site_of(config, "D2") +
                                ": use a longer period or shorter delays, or raise max_table_bytes");
        }
        throw key_error(config, "period",
                        "the outlet filters would need more than " + shortest_decimal(kCountableEntries) +
                            " values, far more than " + budget_text(config));
    }
    const std::optional<TableSizes> sizes = table_sizes(config);
    if (sizes && sizes->bytes() <= config.max_table_bytes) return;
    const std::string scalar = config.scalar_is_double ? "double" : "float";
    std::string key = "period";
    std::string what;
    if (sizes) {
        using pide::GainsTable;
        const pide::TableLengths& n = sizes->lengths;
        const bool point_sensors_dominate =
            config.reconstruction_factor() == 1 &&
            n[GainsTable::j1] + n[GainsTable::spatial_correction] >
                n[GainsTable::g1] + n[GainsTable::j0] + n[GainsTable::outlet_correction];
        if (point_sensors_dominate) key = "sensors";
        std::string listed;
        for (const pide::GainsTableSpec& spec : pide::kGainsTables)
            if (n[spec.table] > 0)
                listed += (listed.empty() ? "" : ", ") + std::string(spec.name) + " " + std::to_string(n[spec.table]);
        what = "the gain tables would take " + std::to_string(sizes->bytes()) + " bytes (" +
               std::to_string(sizes->entries()) + " " + scalar + " values: " + listed + "), more than " +
               budget_text(config);
    } else {
        what = "the gain tables would need more than " + shortest_decimal(kCountableEntries) + " " + scalar +
               " values, far more than " + budget_text(config);
    }
    std::string others;
    for (const std::string other : {"period", "sensors", "D1", "D2"})
        if (other != key) others += ", " + site_of(config, other);
    what += "; their lengths follow from " + key + others +
            ": use a longer period, fewer sensors or shorter delays, or raise max_table_bytes";
    throw key_error(config, key, what);
}

}  // namespace pide::gains
