// The plant's keys: c and f, each an expression (`c`, `f`) or a spline through
// a table file (`c_table`, `f_table`), exactly one of the two; the delays D1, D2.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "key_producers.hpp"
#include "pide/gains/expression.hpp"
#include "pide/gains/fnv1a.hpp"
#include "pide/gains/number_format.hpp"
#include "pide/gains/table_file.hpp"

namespace pide::gains {

namespace {

constexpr std::size_t kDomainSamplesC = 4096;  // intervals of the finiteness check of c
constexpr std::size_t kDomainSamplesF = 256;   // per axis, on 0 <= x <= y <= 1
constexpr double kEndValueTolerance = 1e-9;    // relative to max(1, max |c|)

/// One of the plant's functions, c(x) or f(x, y): its two keys and where it goes in Config.
template <typename Function, typename Spline>
struct PlantFunction {
    std::string_view expression_key, table_key;
    Variables variables;
    Spline (*parse_table)(std::string_view contents, std::string_view source_name);
    Function Config::*function;
    std::string Config::*text;  ///< the expression or the table path, as written
    std::optional<std::uint64_t> Config::*table_digest;
};

const PlantFunction<std::function<double(double)>, CubicSpline> kC{
    "c", "c_table", Variables::x, parse_c_table, &Config::c, &Config::c_text, &Config::c_table_digest};
const PlantFunction<std::function<double(double, double)>, BicubicSpline> kF{
    "f", "f_table", Variables::x_and_y, parse_f_table, &Config::f, &Config::f_text, &Config::f_table_digest};

Expression compile(const KeyReader& key, Variables allowed) {
    try {
        return Expression::compile(key.entry().value, allowed);
    } catch (const ExpressionError& error) {
        key.fail(error.what());
    }
}

/// The table's bytes; its resolved path is added to config.table_files first.
std::string table_contents(const KeyReader& key, const std::filesystem::path& path, Config& config) {
    config.table_files.push_back(path);
    try {
        return read_text_file(path);
    } catch (const TableError& error) {
        key.fail(std::string("unreadable table file: ") + error.what());
    }
}

/// The expression key: read unless the table key is set (a conflict when both are).
template <typename Function, typename Spline>
void read_expression(const PlantFunction<Function, Spline>& plant, const KeyReader& key, Config& config) {
    const ConfigEntries& file = key.file();
    if (file.has(plant.table_key)) {
        if (key.set())
            file.fail(file.at(plant.table_key), "conflicts with key '" + std::string(plant.expression_key) +
                                                    "' on line " + std::to_string(key.entry().line));
        return;
    }
    const Expression expression = compile(key, plant.variables);
    config.*plant.function = [expression](auto... point) { return expression(point...); };
    config.*plant.text = key.entry().value;
}

/// The table key, when set: the file's spline and the digest of its bytes.
template <typename Function, typename Spline>
void read_table(const PlantFunction<Function, Spline>& plant, const KeyReader& key, Config& config) {
    if (!key.set()) return;
    const std::filesystem::path path = resolve_table(key.file().source(), key.entry().value);
    const std::string contents = table_contents(key, path, config);
    try {
        auto spline = std::make_shared<const Spline>(plant.parse_table(contents, path.string()));
        config.*plant.function = [spline](auto... point) { return (*spline)(point...); };
    } catch (const TableError& error) {
        key.fail(error.what());
    }
    config.*plant.text = key.entry().value;
    config.*plant.table_digest = fnv1a64(contents);
}

template <typename Function, typename Spline>
const ConfigEntry& plant_entry(const ConfigEntries& file, const PlantFunction<Function, Spline>& plant) {
    return file.at(file.has(plant.table_key) ? plant.table_key : plant.expression_key);
}

/// max |c| on the samples; fails where c is not finite.
double check_c_finite(const ConfigEntries& file, const Config& config) {
    double c_max = 0.0;
    for (std::size_t i = 0; i <= kDomainSamplesC; ++i) {
        const double x = static_cast<double>(i) / static_cast<double>(kDomainSamplesC);
        const double value = config.c(x);
        if (!std::isfinite(value))
            file.fail(plant_entry(file, kC),
                      "c is not finite at x = " + shortest_decimal(x) + " (value " + shortest_decimal(value) + ")");
        c_max = std::max(c_max, std::fabs(value));
    }
    return c_max;
}

void check_f_finite(const ConfigEntries& file, const Config& config) {
    for (std::size_t i = 0; i <= kDomainSamplesF; ++i) {
        const double x = static_cast<double>(i) / static_cast<double>(kDomainSamplesF);
        for (std::size_t j = i; j <= kDomainSamplesF; ++j) {
            const double y = static_cast<double>(j) / static_cast<double>(kDomainSamplesF);
            const double value = config.f(x, y);
            if (!std::isfinite(value))
                file.fail(plant_entry(file, kF), "f is not finite at x = " + shortest_decimal(x) + ", y = " +
                                                     shortest_decimal(y) + " (value " + shortest_decimal(value) + ")");
        }
    }
}

/// c(0) = c(1) = 0 within kEndValueTolerance of max(1, max |c|) (Assumption 1).
void check_c_ends(const ConfigEntries& file, const Config& config, double c_max) {
    const double tolerance = kEndValueTolerance * std::max(1.0, c_max);
    for (const double x : {0.0, 1.0}) {
        const double value = config.c(x);
        if (std::fabs(value) > tolerance)
            file.fail(plant_entry(file, kC),
                      "c(" + shortest_decimal(x) + ") = " + shortest_decimal(value) +
                          ", but the kernels are continuous only when c(0) = c(1) = 0 (Assumption 1); "
                          "set allow_discontinuous_kernels = true to accept it");
    }
}

}  // namespace

void produce_c(const KeyReader& key, Config& config) { read_expression(kC, key, config); }
void produce_c_table(const KeyReader& key, Config& config) { read_table(kC, key, config); }
void produce_f(const KeyReader& key, Config& config) { read_expression(kF, key, config); }
void produce_f_table(const KeyReader& key, Config& config) { read_table(kF, key, config); }
void produce_d1(const KeyReader& key, Config& config) { config.input_delay_s = key.positive_number(); }
void produce_d2(const KeyReader& key, Config& config) { config.state_delay_s = key.positive_number(); }

void check_plant(const ConfigEntries& file, const Config& config) {
    const double c_max = check_c_finite(file, config);
    check_f_finite(file, config);
    if (!config.allow_discontinuous_kernels) check_c_ends(file, config, c_max);
}

}  // namespace pide::gains
