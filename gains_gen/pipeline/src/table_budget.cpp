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

}  // namespace

std::optional<TableSizes> table_sizes(const Config& config) {
    if (!(entry_bound(config) <= kCountableEntries)) return std::nullopt;
    TableSizes sizes;
    sizes.lengths = pide::table_lengths(gains_settings(config));
    sizes.scalar_bytes = config.scalar_is_double ? sizeof(double) : sizeof(float);
    return sizes;
}

void check_table_budget(const Config& config) {
    const std::optional<TableSizes> sizes = table_sizes(config);
    if (sizes && sizes->bytes() <= config.max_table_bytes) return;
    const std::string scalar = config.scalar_is_double ? "double" : "float";
    std::string key = "period";
    std::string what;
    if (sizes) {
        using pide::GainsTable;
        const pide::TableLengths& n = sizes->lengths;
        const bool point_sensors_dominate =
            config.reconstruction_factor() == 1 && n[GainsTable::j1] + n[GainsTable::spatial_correction] >
                                                       n[GainsTable::g1] + n[GainsTable::j0] +
                                                           n[GainsTable::outlet_correction];
        if (point_sensors_dominate) key = "sensors";
        std::string listed;
        for (const pide::GainsTableSpec& spec : pide::kGainsTables)
            if (n[spec.table] > 0) listed += (listed.empty() ? "" : ", ") + std::string(spec.name) + " " + std::to_string(n[spec.table]);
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
