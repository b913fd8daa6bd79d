#include "pide/gains/csv_writer.hpp"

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

}  // namespace

std::vector<std::pair<std::string, std::string>> csv_files(const Generated& generated) {
    const Config& config = generated.config;
    const std::size_t factor = config.reconstruction_factor();
    std::string j1 = "y,value\n";
    for (std::size_t i = 0; i < generated.tables.j1.size(); ++i)
        j1 += shortest_decimal(pide::layout::spatial_node_position(i, config.sensor_count, factor)) + "," +
              shortest_decimal(generated.tables.j1[i]) + "\n";
    const auto& solution = generated.solve.solution;
    std::string k = "x,y,value\n", j = "s,y,value\n";
    for (std::size_t a = 0; a <= kSurfaceIntervals; ++a) {
        for (std::size_t b = 0; b <= kSurfaceIntervals; ++b) {
            const double first = surface_node(a), second = surface_node(b);
            const std::string point = shortest_decimal(first) + "," + shortest_decimal(second) + ",";
            if (b >= a) k += point + shortest_decimal(solution.k(first, second)) + "\n";
            j += point + shortest_decimal(solution.j(first, second)) + "\n";
        }
    }
    return {
        {"J1.csv", std::move(j1)},
        {"G1.csv", lag_table(generated.tables.g1, config.state_delay_s, config.period_s)},
        {"J0.csv", lag_table(generated.tables.j0, config.input_delay_s, config.period_s)},
        {"K.csv", std::move(k)},
        {"J.csv", std::move(j)},
    };
}

}  // namespace pide::gains
