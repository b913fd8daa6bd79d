#include "pide/gains/csv_writer.hpp"

#include <functional>

#include "pide/gains/number_format.hpp"
#include "pide/layout.hpp"

namespace pide::gains {

namespace {

std::string lag_table(const std::vector<double>& values, double delay_s, double period_s) {
    const auto grid = pide::layout::delay_grid(delay_s, period_s);
    std::string text = "lag,value\n";
    for (std::size_t m = 0; m < values.size(); ++m)
        text += shortest_decimal(pide::layout::lag_s(m, grid, period_s)) + "," + shortest_decimal(values[m]) + "\n";
    return text;
}

double surface_node(std::size_t i) { return static_cast<double>(i) / static_cast<double>(kSurfaceIntervals); }

std::string filter_table(const std::vector<double>& values, double period_s) {
    std::string text = "lag,value\n";
    for (std::size_t l = 0; l < values.size(); ++l)
        text += shortest_decimal(static_cast<double>(l) * period_s) + "," + shortest_decimal(values[l]) + "\n";
    return text;
}

std::string surface(const std::function<double(double, double)>& value, bool triangle) {
    std::string text = triangle ? "x,y,value\n" : "s,y,value\n";
    for (std::size_t a = 0; a <= kSurfaceIntervals; ++a)
        for (std::size_t b = triangle ? a : 0; b <= kSurfaceIntervals; ++b) {
            const double first = surface_node(a), second = surface_node(b);
            text += shortest_decimal(first) + "," + shortest_decimal(second) + "," +
                    shortest_decimal(value(first, second)) + "\n";
        }
    return text;
}

std::vector<std::pair<std::string, std::string>> outlet_files(const Generated& generated) {
    const OutletDesign& outlet = *generated.outlet;
    const auto& gain = outlet.gain;
    const auto& solution = generated.solve.solution;
    std::string p1 = "x,p\n";
    for (std::size_t i = 0; i <= gain.grid(); ++i)
        p1 += shortest_decimal(static_cast<double>(i) / static_cast<double>(gain.grid())) + "," +
              shortest_decimal(gain.injection_node(i) + 0.0) + "\n";  // + 0.0: p(0) = -P(0, 1) = -0 prints as 0
    return {
        {"K.csv", surface([&](double x, double y) { return solution.k(x, y); }, true)},
        {"J.csv", surface([&](double s, double y) { return solution.j(s, y); }, false)},
        {"P1.csv", std::move(p1)},
        {"P.csv", surface([&](double x, double y) { return gain.kernel(x, y); }, true)},
        {"KY.csv", filter_table(generated.filter.k_y, generated.config.period_s)},
        {"KU.csv", filter_table(generated.filter.k_u, generated.config.period_s)},
    };
}

}  // namespace

std::vector<std::string> csv_file_names() {
    return {"J1.csv", "G1.csv", "J0.csv", "K.csv", "J.csv", "P1.csv", "P.csv", "KY.csv", "KU.csv"};
}

std::vector<std::pair<std::string, std::string>> csv_files(const Generated& generated) {
    if (generated.outlet) return outlet_files(generated);
    const Config& config = generated.config;
    const std::size_t factor = config.reconstruction_factor();
    std::string j1 = "y,value\n";
    for (std::size_t i = 0; i < generated.tables.j1.size(); ++i)
        j1 += shortest_decimal(pide::layout::spatial_node_position(i, config.sensor_count, factor)) + "," +
              shortest_decimal(generated.tables.j1[i]) + "\n";
    const auto& solution = generated.solve.solution;
    return {
        {"J1.csv", std::move(j1)},
        {"G1.csv", lag_table(generated.tables.g1, config.state_delay_s, config.period_s)},
        {"J0.csv", lag_table(generated.tables.j0, config.input_delay_s, config.period_s)},
        {"K.csv", surface([&](double x, double y) { return solution.k(x, y); }, true)},
        {"J.csv", surface([&](double s, double y) { return solution.j(s, y); }, false)},
    };
}

}  // namespace pide::gains
