#include "pide/host_sim/run_summary.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "pide/status.hpp"

namespace pide::host_sim {

namespace {

double ratio(double value, double peak) { return peak > 0.0 ? value / peak : 0.0; }

std::string line(const char* key, double value) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%s = %.6g\n", key, value);
    return buffer;
}

}  // namespace

double RunSummary::after_tf_ratio() const { return ratio(after_tf_norm, peak_norm); }
double RunSummary::end_ratio() const { return ratio(end_norm, peak_norm); }
double RunSummary::after_transit_ratio() const { return ratio(max_after_transit_norm, peak_norm); }
double RunSummary::input_after_ratio() const { return ratio(max_input_after, max_abs_input); }

RunSummary summarize(const pide::sim::RunResult& result, double period_s) {
    RunSummary s;
    s.finite_time_s = result.loop_finite_time_s();
    s.plant_grid = result.plant_grid;
    s.period_on_grid = result.period_on_grid;
    s.after_tf_time_s = std::numeric_limits<double>::quiet_NaN();
    s.after_tf_norm = std::numeric_limits<double>::quiet_NaN();
    bool after_found = false;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double transit_from_s = result.loop_finite_time_s() + 1.0 - 0.5 * period_s;
    const double quiet_from_s = result.loop_input_quiet_s() - 0.5 * period_s;
    s.max_after_transit_norm = nan;
    s.max_input_after = nan;
    const auto raise = [](double& max, double value) { max = std::isnan(max) ? value : std::max(max, value); };
    for (const pide::sim::TraceRow& row : result.trace) {
        if (row.u_norm > s.peak_norm || &row == &result.trace.front()) {
            s.peak_norm = row.u_norm;
            s.peak_time_s = row.t_s;
        }
        s.max_abs_input = std::max(s.max_abs_input, std::fabs(row.input));
        s.flagged_steps += row.status != pide::kStatusOk ? 1 : 0;
        s.safe_output_steps += (row.status & pide::kSafeOutput) != 0 ? 1 : 0;
        s.bad_samples += row.bad_samples;
        if (row.t_s >= transit_from_s) raise(s.max_after_transit_norm, row.u_norm);
        if (row.t_s >= quiet_from_s) raise(s.max_input_after, std::fabs(row.input));
        if (!after_found && row.t_s > s.finite_time_s + 0.5 * period_s) {
            after_found = true;
            s.after_tf_time_s = row.t_s;
            s.after_tf_norm = row.u_norm;
        }
    }
    if (result.pil) s.pil = pil_load(*result.pil, period_s);
    if (!result.trace.empty()) {
        s.end_time_s = result.trace.back().t_s;
        s.end_norm = result.trace.back().u_norm;
    }
    return s;
}

namespace {

/// The measured numbers in the order of both files (summary.txt, summary.json).
std::vector<std::pair<const char*, double>> measured_values(const RunSummary& s) {
    return {{"finite_time_s", s.finite_time_s},
            {"peak_norm", s.peak_norm},
            {"peak_time_s", s.peak_time_s},
            {"after_tf_time_s", s.after_tf_time_s},
            {"after_tf_norm", s.after_tf_norm},
            {"after_tf_over_peak", s.after_tf_ratio()},
            {"max_after_transit_norm", s.max_after_transit_norm},
            {"max_after_transit_over_peak", s.after_transit_ratio()},
            {"max_input_after", s.max_input_after},
            {"max_input_after_over_peak", s.input_after_ratio()},
            {"end_time_s", s.end_time_s},
            {"end_norm", s.end_norm},
            {"end_over_peak", s.end_ratio()},
            {"max_abs_input", s.max_abs_input}};
}

/// The counts after plant_grid and plant_period_on_grid, as integers in both files.
std::vector<std::pair<const char*, std::size_t>> counted_values(const RunSummary& s) {
    return {
        {"flagged_steps", s.flagged_steps}, {"safe_output_steps", s.safe_output_steps}, {"bad_samples", s.bad_samples}};
}

std::string json_quoted(const std::string& value) {
    std::string out = "\"";
    for (const char ch : value) {
        if (static_cast<unsigned char>(ch) < 0x20) continue;
        if (ch == '"' || ch == '\\') out += '\\';
        out += ch;
    }
    return out + "\"";
}

}  // namespace

std::string summary_json(const RunSummary& s, const std::string& caption) {
    std::string text = "{\n  \"caption\": " + json_quoted(caption);
    const auto add = [&text](const char* key, const std::string& value) {
        text += ",\n  \"";
        text += key;
        text += "\": " + value;
    };
    char buffer[40];
    for (const auto& [key, value] : measured_values(s)) {
        std::snprintf(buffer, sizeof buffer, "%.9g", value);
        add(key, std::isfinite(value) ? std::string(buffer) : std::string("null"));
    }
    add("plant_grid", std::to_string(s.plant_grid));
    add("plant_period_on_grid", s.period_on_grid ? "true" : "false");
    for (const auto& [key, value] : counted_values(s)) add(key, std::to_string(value));
    add("faults", s.faults.empty() ? "null" : json_quoted(s.faults));
    return text + "\n}\n";
}

std::string summary_text(const RunSummary& s) {
    std::string text;
    for (const auto& [key, value] : measured_values(s)) text += line(key, value);
    text += "plant_grid = " + std::to_string(s.plant_grid) + "\n";
    text += std::string("plant_period_on_grid = ") +
            (s.period_on_grid ? "1" : "0 (samples at the nearest plant step)") + "\n";
    for (const auto& [key, value] : counted_values(s)) text += std::string(key) + " = " + std::to_string(value) + "\n";
    if (!s.faults.empty()) text += "faults = " + s.faults + "\n";
    if (s.pil) text += pil_load_text(*s.pil);
    return text;
}

}  // namespace pide::host_sim
