#include "pide/host_sim/sweep_outputs.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "pide/plot/colour_map_chart.hpp"
#include "pide/plot/text_format.hpp"

namespace pide::host_sim {

namespace {

std::vector<double> distinct_sorted(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    return values;
}

std::size_t index_of(const std::vector<double>& nodes, double value) {
    return static_cast<std::size_t>(std::lower_bound(nodes.begin(), nodes.end(), value) - nodes.begin());
}

}  // namespace

std::string sweep_csv(const pide::sim::SweepResult& result) {
    std::string out = "period,d1_offset,d2_offset,growth_per_unit_time,accepted,conclusive\n";
    char buffer[200];
    for (const auto& p : result.points) {
        std::snprintf(buffer, sizeof buffer, "%.9g,%.9g,%.9g,%.9g,%d,%d\n", p.period_s, p.d1_offset_s, p.d2_offset_s,
                      p.growth_per_unit_time, p.verdict == pide::sim::Verdict::accepted ? 1 : 0,
                      p.verdict == pide::sim::Verdict::inconclusive ? 0 : 1);
        out += buffer;
    }
    return out;
}

std::vector<SweepPlot> sweep_plots(const pide::sim::SweepResult& result, const std::string& config_name,
                                   double accept_below) {
    std::vector<double> periods;
    for (const auto& p : result.points) {
        if (std::find(periods.begin(), periods.end(), p.period_s) == periods.end()) periods.push_back(p.period_s);
    }
    std::vector<SweepPlot> plots;
    for (std::size_t k = 0; k < periods.size(); ++k) {
        std::vector<double> d1, d2;
        std::size_t inconclusive = 0;
        for (const auto& p : result.points) {
            if (p.period_s != periods[k]) continue;
            d1.push_back(p.d1_offset_s);
            d2.push_back(p.d2_offset_s);
            if (p.verdict == pide::sim::Verdict::inconclusive) ++inconclusive;
        }
        pide::plot::ColourMapChart chart;
        chart.field.horizontal = distinct_sorted(d1);
        chart.field.vertical = distinct_sorted(d2);
        chart.field.values.assign(chart.field.horizontal.size() * chart.field.vertical.size(), 0.0);
        std::vector<bool> filled(chart.field.values.size(), false);
        chart.inconclusive.assign(chart.field.values.size(), false);
        for (const auto& p : result.points) {
            if (p.period_s != periods[k]) continue;
            const std::size_t cell = index_of(chart.field.horizontal, p.d1_offset_s) * chart.field.vertical.size() +
                                     index_of(chart.field.vertical, p.d2_offset_s);
            chart.field.values[cell] = p.growth_per_unit_time;
            chart.inconclusive[cell] = p.verdict == pide::sim::Verdict::inconclusive;
            filled[cell] = true;
        }
        if (std::find(filled.begin(), filled.end(), false) != filled.end()) {
            throw std::invalid_argument("sweep points do not form a full grid of offsets");
        }
        chart.title = "growth per unit time, " + config_name + ", T = " + pide::plot::compact_number(periods[k]) +
                      "; crossed: above " + pide::plot::compact_number(accept_below) + ", not accepted";
        if (inconclusive > 0)
            chart.title += "; ringed (?): " + std::to_string(inconclusive) + " inconclusive (sweep.csv)";
        if (result.saturation_removed) chart.title += "; linear loop (saturation not applied)";
        chart.horizontal_label = "D1 offset (plant - design) [s]";
        chart.vertical_label = "D2 offset (plant - design) [s]";
        chart.value_label = "growth factor per s [-]";
        chart.palette = pide::plot::Palette::sequential;
        chart.symmetric_range = false;
        chart.levels = 0;
        chart.mark_at_or_above = accept_below;
        chart.annotate_values = true;
        const std::string file = periods.size() == 1 ? "sweep.svg" : "sweep_" + std::to_string(k + 1) + ".svg";
        plots.push_back({file, periods[k], pide::plot::render_colour_map(chart)});
    }
    return plots;
}

}  // namespace pide::host_sim
