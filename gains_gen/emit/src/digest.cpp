#include "pide/gains/digest.hpp"

#include <cctype>
#include <cstdio>

#include "pide/gains/number_format.hpp"
#include "pide/gains_format.hpp"

namespace pide::gains {

namespace {

std::string without_spaces(std::string_view text) {
    std::string result;
    for (const char ch : text)
        if (!std::isspace(static_cast<unsigned char>(ch))) result += ch;
    return result;
}

}  // namespace

std::string hex_digest(std::uint64_t digest) {
    char buffer[19];
    std::snprintf(buffer, sizeof buffer, "0x%016llx", static_cast<unsigned long long>(digest));
    return buffer;
}

std::string canonical_form(const Config& config) {
    std::string text;
    const auto line = [&text](std::string_view key, const std::string& value) {
        text += key;
        text += '=';
        text += value;
        text += '\n';
    };
    line("format_version", std::to_string(pide::kGainsFormatVersion));
    if (config.c_table_digest)
        line("c_table", hex_digest(*config.c_table_digest));
    else
        line("c", without_spaces(config.c_text));
    if (config.f_table_digest)
        line("f_table", hex_digest(*config.f_table_digest));
    else
        line("f", without_spaces(config.f_text));
    line("D1", shortest_decimal(config.input_delay_s));
    line("D2", shortest_decimal(config.state_delay_s));
    line("period", shortest_decimal(config.period_s));
    const bool outlet = config.feedback == pide::Feedback::outlet;
    if (!outlet) line("sensors", std::to_string(config.sensor_count));
    line("grid", config.grid ? std::to_string(*config.grid) : "auto");
    line("tolerance", shortest_decimal(config.relative_tolerance));
    line("max_grid", std::to_string(config.max_grid));
    line("quadrature", pide::quadrature_name(config.quadrature));
    line("scalar", config.scalar_is_double ? "double" : "float");
    line("namespace", config.name_space);
    line("output_filter_tau", shortest_decimal(config.output_filter_tau_s));
    line("saturation", config.saturation ? shortest_decimal(config.saturation->first) + "," +
                                               shortest_decimal(config.saturation->second)
                                         : "none");
    if (!outlet) {
        line("reconstruction", config.reconstruction == Reconstruction::automatic ? "auto" : "off");
        line("source_correction", config.source_correction ? "on" : "off");
        line("hold_midpoint", config.hold_midpoint == HoldMidpoint::automatic ? "auto"
                              : config.hold_midpoint == HoldMidpoint::on      ? "on"
                                                                              : "off");
    }
    line("allow_discontinuous_kernels", config.allow_discontinuous_kernels ? "true" : "false");
    // Only when set, so that the digests of configurations without them stay as they were.
    if (config.sensor_range)
        line("sensor_range",
             shortest_decimal(config.sensor_range->first) + "," + shortest_decimal(config.sensor_range->second));
    if (config.command_limit) line("command_limit", shortest_decimal(*config.command_limit));
    // Only when not the default (auto, the scalar's tolerance), for the same reason.
    if (config.history_sums != HistorySumsSetting::automatic)
        line("history_sums", history_sums_setting_name(config.history_sums));
    if (config.history_tolerance) line("history_tolerance", shortest_decimal(*config.history_tolerance));
    // Outlet feedback only, so that the digests of state-feedback configurations stay as they were.
    if (outlet) {
        line("feedback", pide::feedback_name(config.feedback));
        line("filter_tolerance", shortest_decimal(config.filter_tolerance));
    }
    return text;
}

std::uint64_t config_digest(const Config& config) { return fnv1a64(canonical_form(config)); }

}  // namespace pide::gains
