#include "pide/gains/generate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "pide/gains/number_format.hpp"
#include "pide/gains/observer_grid.hpp"
#include "pide/gains/table_budget.hpp"

namespace pide::gains {

namespace {

/// What the solver saw of one coefficient: its first non-finite sample, and
/// its sample of largest magnitude, at the points the solver evaluated.
struct SampleWatch {
    bool non_finite = false;
    double largest = 0.0;  ///< |value|, or the non-finite value once one is seen
    double x = 0.0, y = 0.0;
    void see(double value, double at_x, double at_y) {
        if (non_finite) return;
        if (!std::isfinite(value)) {
            non_finite = true;
            largest = value;
        } else if (std::fabs(value) > largest) {
            largest = std::fabs(value);
        } else {
            return;
        }
        x = at_x;
        y = at_y;
    }
};

struct PlantWatch {
    SampleWatch c, f;
};

/// config.plant() with c and f recorded at every point the solver evaluates
/// (the values themselves are unchanged). f is watched on x <= y, where it is
/// used; the solver samples rows and columns of the whole square and a check
/// lattice (separable f), or every node (general f, and whenever a sample of
/// the cross approximation is not finite).
pide::solver::Plant watched_plant(const Config& config, const std::shared_ptr<PlantWatch>& watch) {
    pide::solver::Plant plant = config.plant();
    plant.c = [c = config.c, watch](double x) {
        const double value = c(x);
        watch->c.see(value, x, 0.0);
        return value;
    };
    plant.f = [f = config.f, watch](double x, double y) {
        const double value = f(x, y);
        if (x <= y) watch->f.see(value, x, y);
        return value;
    };
    return plant;
}

/// The coefficient a failure of the kernels is put down to: the one with a
/// non-finite sample, else the one with the larger sample.
struct Blame {
    std::string name;  ///< "c" or "f"
    std::string key;   ///< "c", "c_table", "f" or "f_table"
    const SampleWatch* seen;
    std::string at;  ///< "x = .." or "x = .., y = .."
};

Blame blame_of(const Config& config, const PlantWatch& watch) {
    const bool blame_f = watch.f.non_finite || (!watch.c.non_finite && watch.f.largest >= watch.c.largest);
    Blame blame;
    blame.seen = blame_f ? &watch.f : &watch.c;
    blame.name = blame_f ? "f" : "c";
    blame.key = config.key_sites.count(blame.name + "_table") != 0 ? blame.name + "_table" : blame.name;
    blame.at = "x = " + shortest_decimal(blame.seen->x);
    if (blame_f) blame.at += ", y = " + shortest_decimal(blame.seen->y);
    return blame;
}

/// The key ('c' or 'c_table', 'f' or 'f_table') that gave the solver a
/// non-finite sample, or, when every sample was finite but the kernels were
/// not, the one with the larger sample: a ConfigError naming file, line and
/// value for a non-finite sample, else a NumericalError that names the key.
[[noreturn]] void kernel_failure(const Config& config, const PlantWatch& watch, double max_abs, double estimate) {
    const Blame blame = blame_of(config, watch);
    if (blame.seen->non_finite)
        throw key_error(config, blame.key,
                        blame.name + " is not finite at " + blame.at + " (value " +
                            shortest_decimal(blame.seen->largest) +
                            "), a sample point of the kernel solver (the validation's coarser check missed it)");
    throw NumericalError(key_error(config, blame.key,
                                   "numerical failure: the kernels are not finite (max |kernel| " +
                                       shortest_decimal(max_abs) + ", error estimate " + shortest_decimal(estimate) +
                                       ") although c and f are finite on the solver's samples; |" + blame.name +
                                       "| reaches " + shortest_decimal(blame.seen->largest) + " at " + blame.at +
                                       " (the larger of the two): the kernels overflow")
                             .what());
}

/// Throws NumericalError when a table entry is not finite or overflows the
/// scalar; with a watch (tables sampled from the kernels), the message names
/// the key of c or f with the larger sample, as kernel_failure does.
void check_table(const Config& config, const std::vector<double>& table, std::size_t expected_size, const char* name,
                 const PlantWatch* watch = nullptr) {
    if (table.size() != expected_size)
        throw std::logic_error(std::string("table ") + name + " has " + std::to_string(table.size()) +
                               " entries, pide::table_lengths expects " + std::to_string(expected_size));
    const double largest = config.scalar_is_double ? std::numeric_limits<double>::max()
                                                   : static_cast<double>(std::numeric_limits<float>::max());
    auto failure = [&](const std::string& what) {
        if (watch == nullptr) throw NumericalError(config.source_path + ": numerical failure: " + what);
        const Blame blame = blame_of(config, *watch);
        throw NumericalError(key_error(config, blame.key,
                                       "numerical failure: " + what + "; |" + blame.name + "| reaches " +
                                           shortest_decimal(blame.seen->largest) + " at " + blame.at +
                                           " (the larger of c and f on the solver's samples)")
                                 .what());
    };
    for (std::size_t i = 0; i < table.size(); ++i) {
        if (!std::isfinite(table[i]))
            failure(std::string("table ") + name + "[" + std::to_string(i) + "] is not finite (" +
                    shortest_decimal(table[i]) + ")");
        if (std::fabs(table[i]) > largest)
            failure(std::string("table ") + name + "[" + std::to_string(i) + "] = " + shortest_decimal(table[i]) +
                    " overflows scalar = float");
    }
}

/// pide::check_gains() on the header as written (tables at its scalar): the
/// rules pide::Controller checks at compile time, so that gains_gen never
/// writes a header the firmware rejects (e.g. 1 - c_0 == 0, c_0 = w_0 T J(0,0)).
template <class TableScalar>
pide::GainsCheck check_contract(const Generated& generated, const pide::GainsSettings& settings) {
    std::vector<TableScalar> stored[pide::kGainsTableCount];
    const TableScalar* data[pide::kGainsTableCount] = {};
    pide::TableLengths lengths;
    for (const pide::GainsTableSpec& spec : pide::kGainsTables) {
        const auto t = static_cast<std::size_t>(spec.table);
        for (const double value : generated.table(spec.table)) stored[t].push_back(static_cast<TableScalar>(value));
        data[t] = stored[t].data();
        lengths[spec.table] = stored[t].size();
    }
    return pide::check_gains(settings, pide::table_lengths(settings), lengths, data);
}

/// The automatic grid's failure, naming tolerance and max_grid and where they are set:
/// "FILE:LINE: key 'tolerance': value '1e-13': numerical failure: ... (estimate e at
/// grid N; max_grid on line 9); raise max_grid or tolerance" (the first of the two
/// keys the file sets leads; neither: "FILE: key 'tolerance': ...").
NumericalError unreachable_tolerance(const Config& config, const pide::solver::AutoSolve& solve) {
    const auto site = [&config](const std::string& key) {
        const auto found = config.key_sites.find(key);
        return found == config.key_sites.end() ? key + " not set: the default"
                                               : key + " on line " + std::to_string(found->second.line);
    };
    const bool tolerance_set = config.key_sites.count("tolerance") != 0;
    const bool max_grid_set = config.key_sites.count("max_grid") != 0;
    const std::string lead = tolerance_set || !max_grid_set ? "tolerance" : "max_grid";
    const std::string other = !tolerance_set && !max_grid_set ? "tolerance and max_grid not set: the defaults"
                                                              : site(lead == "tolerance" ? "max_grid" : "tolerance");
    return NumericalError(key_error(config, lead,
                                    "numerical failure: the automatic grid cannot reach relative error " +
                                        shortest_decimal(config.relative_tolerance) +
                                        " within max_grid = " + std::to_string(config.max_grid) + " (estimate " +
                                        shortest_decimal(solve.error_estimate) + " at grid " +
                                        std::to_string(solve.grid) + "; " + other + "); raise max_grid or tolerance")
                              .what());
}

}  // namespace

std::vector<double> as_stored(const Config& config, const std::vector<double>& table) {
    std::vector<double> stored(table);
    if (!config.scalar_is_double)
        for (double& value : stored) value = static_cast<double>(static_cast<float>(value));
    return stored;
}

const std::vector<double>& Generated::table(pide::GainsTable t) const {
    switch (t) {
    case pide::GainsTable::j1: return tables.j1;
    case pide::GainsTable::g1: return tables.g1;
    case pide::GainsTable::j0: return tables.j0;
    case pide::GainsTable::spatial_correction: return correction.spatial;
    case pide::GainsTable::outlet_correction: return correction.outlet;
    case pide::GainsTable::jump_correction: return correction.jump;
    case pide::GainsTable::k_y: return filter.k_y;
    case pide::GainsTable::k_u: return filter.k_u;
    case pide::GainsTable::outlet_history_sums: return history.outlet;
    case pide::GainsTable::input_history_sums: return history.input;
    }
    throw std::logic_error("Generated::table: unknown table");
}

pide::GainsSettings gains_settings(const Config& config) {
    pide::GainsSettings s;
    s.input_delay_s = config.input_delay_s;
    s.state_delay_s = config.state_delay_s;
    s.period_s = config.period_s;
    s.sensor_count = config.sensor_count;
    s.quadrature = config.quadrature;
    s.output_filter_tau_s = config.output_filter_tau_s;
    s.saturation_enabled = config.saturation.has_value();
    s.saturation_lo = config.saturation ? config.saturation->first : 0.0;
    s.saturation_hi = config.saturation ? config.saturation->second : 0.0;
    s.sensor_range_enabled = config.sensor_range.has_value();
    s.sensor_range_lo = config.sensor_range ? config.sensor_range->first : 0.0;
    s.sensor_range_hi = config.sensor_range ? config.sensor_range->second : 0.0;
    s.command_limit_enabled = config.command_limit.has_value();
    s.command_limit = config.command_limit.value_or(0.0);
    s.reconstruction_factor = config.reconstruction_factor();
    s.source_correction = config.source_correction_active();
    s.hold_midpoint = config.hold_midpoint_active();
    s.feedback = config.feedback;
    return s;
}

pide::GainsSettings gains_settings(const Generated& generated) {
    pide::GainsSettings s = gains_settings(generated.config);
    if (s.feedback == pide::Feedback::outlet) {
        s.outlet_filter_count = generated.filter.k_y.size();
        s.input_filter_count = generated.filter.k_u.size();
        s.outlet_jump_lag = generated.outlet ? generated.outlet->outlet_jump_lag : 0;
    }
    s.history_sums = generated.history.outlet.empty() ? pide::HistorySums::direct : pide::HistorySums::exponential;
    s.outlet_history_words = generated.history.outlet.size();
    s.input_history_words = generated.history.input.size();
    return s;
}

pide::LawShape law_shape(const Config& config) { return pide::law_shape(gains_settings(config)); }
pide::LawShape law_shape(const Generated& generated) { return pide::law_shape(gains_settings(generated)); }

std::size_t outlet_gain_grid(std::size_t observer_grid) {
    constexpr std::size_t kMultiple = 4;
    constexpr std::size_t kLargest = 4096;
    const std::size_t multiple =
        std::max<std::size_t>(1, std::min(kMultiple, kLargest / std::max<std::size_t>(observer_grid, 1)));
    return multiple * observer_grid;
}

namespace {

/// The observer gain and the two filters of an outlet-feedback configuration.
void design_outlet(Generated& generated) {
    const Config& config = generated.config;
    const std::optional<std::size_t> grid = observer_grid(config.period_s, config.input_delay_s, config.state_delay_s);
    if (!grid)
        throw key_error(config, "period",
                        observer_grid_problem(config.period_s, config.input_delay_s, config.state_delay_s));
    const auto start = std::chrono::steady_clock::now();
    pide::solver::ObserverGain gain = pide::solver::solve_observer_gain(config.plant(), outlet_gain_grid(*grid));
    if (!gain.all_finite()) {
        const std::string key = config.key_sites.count("f_table") != 0 ? "f_table" : "f";
        throw NumericalError(key_error(config, key,
                                       "numerical failure: the observer gain P is not finite on grid " +
                                           std::to_string(gain.grid()) + " (max |p| " +
                                           shortest_decimal(gain.max_abs_injection()) + ")")
                                 .what());
    }
    pide::solver::FirOptions options;
    options.tail_tolerance = config.filter_tolerance;
    pide::solver::OutletFir fir =
        pide::solver::outlet_fir(generated.solve.solution, gain, config.period_s, config.quadrature, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    generated.filter.k_y = std::move(fir.k_y);
    generated.filter.k_u = std::move(fir.k_u);
    generated.outlet = OutletDesign{std::move(gain),   fir.y_window,        fir.u_window, fir.observer_grid,
                                    fir.observer_rank, fir.outlet_jump_lag, seconds};
}

}  // namespace

Generated generate(const Config& config, bool surfaces) {
    pide::solver::AutoOptions options;
    options.solve.surfaces = surfaces;
    options.grid = config.grid;
    options.relative_tolerance = config.relative_tolerance;
    options.max_grid = config.max_grid;
    const auto watch = std::make_shared<PlantWatch>();
    pide::solver::AutoSolve solve = pide::solver::solve_auto(watched_plant(config, watch), options);
    if (watch->c.non_finite || watch->f.non_finite || !std::isfinite(solve.max_abs) ||
        !std::isfinite(solve.error_estimate))
        kernel_failure(config, *watch, solve.max_abs, solve.error_estimate);
    if (!config.grid && !solve.reached_tolerance) throw unreachable_tolerance(config, solve);
    const bool outlet = config.feedback == pide::Feedback::outlet;
    Generated generated{config, std::move(solve), {}, {}, {}, {}, {}};
    if (!outlet)
        generated.tables = pide::solver::sample_tables(generated.solve.solution, config.period_s, config.sensor_count,
                                                       config.reconstruction_factor());
    // The kernel samples first (the correction reads j1 as stored), then the coefficient tables.
    auto check_tables = [&](pide::TableGroup group) {
        const pide::TableLengths lengths = pide::table_lengths(gains_settings(generated));
        for (const pide::GainsTableSpec& spec : pide::kGainsTables)
            if (spec.group == group)
                check_table(config, generated.table(spec.table), lengths[spec.table], spec.name,
                            group == pide::TableGroup::kernel ? watch.get() : nullptr);
    };
    check_tables(pide::TableGroup::kernel);
    const std::vector<double> j1 = as_stored(config, generated.tables.j1);
    const pide::LawShape shape = law_shape(config);
    if (shape.jump_slots > 0) {
        const pide::solver::KernelSolution& solution = generated.solve.solution;
        const auto j1_at = [&](double y) { return solution.j1(y); };
        const auto g1_at = [&](double y) { return solution.g1(y); };
        const std::vector<double> node_kernel = pide::gains::hold_midpoint_node_kernel(shape, j1_at, g1_at, config.f);
        generated.correction = pide::gains::build_source_correction(shape, node_kernel.data(), config.c, config.f);
        pide::gains::add_hold_midpoint(shape, j1, as_stored(config, generated.tables.g1), node_kernel, j1_at, g1_at,
                                       generated.correction);
    } else {
        generated.correction = pide::gains::build_source_correction(shape, j1.data(), config.c, config.f);
    }
    check_tables(pide::TableGroup::correction);
    if (outlet) {
        design_outlet(generated);
        check_table_budget(generated);
    }
    check_tables(pide::TableGroup::filter);
    if (config.history_sums != HistorySumsSetting::direct) generated.history = design_history_sums(generated);
    const pide::GainsSettings settings = gains_settings(generated);
    const pide::GainsCheck contract = config.scalar_is_double ? check_contract<double>(generated, settings)
                                                              : check_contract<float>(generated, settings);
    if (!contract.ok())
        throw NumericalError(key_error(config, "period",
                                       std::string("numerical failure: the header would break a rule of "
                                                   "pide/gains_format.hpp that pide::Controller checks (table ") +
                                           pide::kGainsTables[static_cast<std::size_t>(contract.table)].name +
                                           "): " + pide::gains_rule_message(contract.rule))
                                 .what());
    return generated;
}

}  // namespace pide::gains
