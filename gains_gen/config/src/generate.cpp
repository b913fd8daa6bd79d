#include "pide/gains/generate.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "pide/gains/number_format.hpp"
#include "pide/layout.hpp"

namespace pide::gains {

namespace {

void check_table(const Config& config, const std::vector<double>& table, std::size_t expected_size,
                 const char* name) {
    if (table.size() != expected_size)
        throw std::logic_error(std::string("table ") + name + " has " + std::to_string(table.size()) +
                               " entries, pide::layout expects " + std::to_string(expected_size));
    const double largest = config.scalar_is_double ? std::numeric_limits<double>::max()
                                                   : static_cast<double>(std::numeric_limits<float>::max());
    for (std::size_t i = 0; i < table.size(); ++i) {
        if (!std::isfinite(table[i]))
            throw NumericalError(config.source_path + ": numerical failure: table " + name + "[" + std::to_string(i) +
                                 "] is not finite (" + shortest_decimal(table[i]) + ")");
        if (std::fabs(table[i]) > largest)
            throw NumericalError(config.source_path + ": numerical failure: table " + name + "[" + std::to_string(i) +
                                 "] = " + shortest_decimal(table[i]) + " overflows scalar = float");
    }
}

std::vector<double> as_stored(const Config& config, const std::vector<double>& table) {
    std::vector<double> stored(table);
    if (!config.scalar_is_double)
        for (double& value : stored) value = static_cast<double>(static_cast<float>(value));
    return stored;
}

}  // namespace

pide::LawShape law_shape(const Config& config) {
    return pide::make_law_shape(config.quadrature, config.sensor_count, config.reconstruction_factor(),
                                config.period_s, config.input_delay_s, config.state_delay_s,
                                config.source_correction_active());
}

Generated generate(const Config& config) {
    pide::kernels::AutoOptions options;
    options.grid = config.grid;
    options.relative_tolerance = config.relative_tolerance;
    options.max_grid = config.max_grid;
    pide::kernels::AutoSolve solve = pide::kernels::solve_auto(config.plant(), options);
    if (!std::isfinite(solve.max_abs) || !std::isfinite(solve.error_estimate))
        throw NumericalError(config.source_path + ": numerical failure: the kernels are not finite (max |kernel| " +
                             shortest_decimal(solve.max_abs) + ", error estimate " +
                             shortest_decimal(solve.error_estimate) + ")");
    if (!config.grid && !solve.reached_tolerance)
        throw NumericalError(config.source_path + ": numerical failure: the automatic grid cannot reach relative error " +
                             shortest_decimal(config.relative_tolerance) + " within max_grid = " +
                             std::to_string(config.max_grid) + " (estimate " + shortest_decimal(solve.error_estimate) +
                             " at grid " + std::to_string(solve.grid) + "); raise max_grid or tolerance");
    const std::size_t factor = config.reconstruction_factor();
    pide::kernels::ControllerTables tables =
        pide::kernels::sample_tables(solve.solution, config.period_s, config.sensor_count, factor);
    check_table(config, tables.j1, pide::layout::spatial_node_count(config.sensor_count, factor), "j1");
    check_table(config, tables.g1, pide::layout::delay_grid(config.state_delay_s, config.period_s).node_count, "g1");
    check_table(config, tables.j0, pide::layout::delay_grid(config.input_delay_s, config.period_s).node_count, "j0");
    const pide::LawShape shape = law_shape(config);
    const std::vector<double> j1 = as_stored(config, tables.j1);
    pide::SourceCorrectionTables correction = pide::build_source_correction(shape, j1.data(), config.c, config.f);
    check_table(config, correction.spatial, shape.spatial_correction_size(), "spatial_correction");
    check_table(config, correction.outlet, shape.outlet_correction_length, "outlet_correction");
    return Generated{config, std::move(solve), std::move(tables), std::move(correction)};
}

}  // namespace pide::gains
