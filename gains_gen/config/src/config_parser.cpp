#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "pide/gains/config.hpp"
#include "pide/gains/nearest_name.hpp"
#include "pide/gains/fnv1a.hpp"
#include "pide/gains/expression.hpp"
#include "pide/gains/number_format.hpp"
#include "pide/gains/observer_grid.hpp"
#include "pide/gains/table_file.hpp"
#include "namespace_name.hpp"
#include "pide/layout.hpp"
#include "text.hpp"

namespace pide::gains {

namespace {

using text::quoted;
using text::trim;

constexpr std::size_t kDomainSamplesC = 4096;  // intervals of the finiteness check of c
constexpr std::size_t kDomainSamplesF = 256;   // per axis, on 0 <= x <= y <= 1
constexpr double kEndValueTolerance = 1e-9;    // relative to max(1, max |c|)
constexpr std::string_view kGridLimitReason = ": the solver needs about 16 N^2 bytes, 1.7 GB at the limit";

constexpr std::array<std::string_view, 27> kKnownKeys{"c",
                                                      "f",
                                                      "c_table",
                                                      "f_table",
                                                      "D1",
                                                      "D2",
                                                      "period",
                                                      "sensors",
                                                      "grid",
                                                      "quadrature",
                                                      "scalar",
                                                      "namespace",
                                                      "output_filter_tau",
                                                      "saturation",
                                                      "reconstruction",
                                                      "allow_discontinuous_kernels",
                                                      "tolerance",
                                                      "max_grid",
                                                      "source_correction",
                                                      "max_table_bytes",
                                                      "feedback",
                                                      "filter_tolerance",
                                                      "sensor_range",
                                                      "command_limit",
                                                      "hold_midpoint",
                                                      "history_sums",
                                                      "history_tolerance"};

struct Entry {
    std::size_t line = 0;
    std::string key;
    std::string value;
};

/// One non-blank line of a configuration: key and value, or (no key) the
/// content of a line without '='.
struct RawLine {
    std::optional<std::string_view> key;
    std::string_view value;
};

/// The next non-blank, non-comment line (text::Lines skips a byte order mark
/// at the start); line is its number.
std::optional<RawLine> next_line(text::Lines& lines, std::size_t& line) {
    std::string_view content;
    while (lines.next(content, line)) {
        content = trim(content.substr(0, content.find('#')));
        if (content.empty()) continue;
        const std::size_t equals = content.find('=');
        if (equals == std::string_view::npos) return RawLine{std::nullopt, content};
        return RawLine{trim(content.substr(0, equals)), trim(content.substr(equals + 1))};
    }
    return std::nullopt;
}

/// A table path of a configuration at source: absolute, or relative to its directory.
std::filesystem::path resolve_table(std::string_view source, const std::string& path) {
    const std::filesystem::path table(path);
    if (table.is_absolute()) return table;
    return std::filesystem::path(source).parent_path() / table;
}

class Parser {
public:
    explicit Parser(std::string_view source_name) : source_(source_name) {}

    Config run(std::string_view text) {
        read_entries(text);
        Config config;
        config.source_path = source_;
        parse_plant(config);
        config.input_delay_s = positive_number("D1");
        config.state_delay_s = positive_number("D2");
        config.period_s = positive_number("period");
        check_history_lag("D1", config.input_delay_s, config.period_s, "input history");
        check_history_lag("D2", config.state_delay_s, config.period_s, "outlet history");
        parse_feedback(config);
        config.sensor_count = config.feedback == pide::Feedback::outlet ? 1 : integer_at_least("sensors", 3);
        if (has("grid")) config.grid = integer_in("grid", 4, kLargestGrid, kGridLimitReason);
        if (has("max_grid")) config.max_grid = integer_in("max_grid", kSmallestMaxGrid, kLargestGrid, kGridLimitReason);
        if (has("tolerance")) {
            config.relative_tolerance = number("tolerance");
            if (!(config.relative_tolerance > 0.0 && config.relative_tolerance < 1.0))
                fail(at("tolerance"), "must be > 0 and < 1");
        }
        parse_choices(config);
        check_hold_midpoint(config);
        config.history_sums = choice<pide::HistorySums, 2>(
            "history_sums", {{{"exponential", pide::HistorySums::exponential}, {"direct", pide::HistorySums::direct}}},
            pide::HistorySums::direct);
        if (has("history_tolerance")) {
            if (config.history_sums == pide::HistorySums::direct)
                fail(at("history_tolerance"),
                     "applies to history_sums = exponential only; remove it or set "
                     "history_sums = exponential");
            config.history_tolerance = number("history_tolerance");
            if (!(*config.history_tolerance > 0.0 && *config.history_tolerance < 1e-2))
                fail(at("history_tolerance"), "must be > 0 and < 0.01");
        }
        if (has("output_filter_tau")) {
            config.output_filter_tau_s = number("output_filter_tau");
            if (config.output_filter_tau_s < 0.0) fail(at("output_filter_tau"), "must be >= 0");
            check_filter_gain(config);
        }
        if (has("saturation")) config.saturation = saturation(config);
        if (has("sensor_range")) config.sensor_range = sensor_range(config);
        if (has("command_limit")) config.command_limit = command_limit(config);
        if (has("max_table_bytes")) {
            config.max_table_bytes = integer_in("max_table_bytes", 1, kLargestMaxTableBytes, " (1 TiB)");
        }
        validate_plant(config);
        for (const auto& [key, entry] : entries_)
            config.key_sites.emplace(key, Config::KeySite{entry.line, entry.value});
        return config;
    }

private:
    [[noreturn]] void fail(const Entry& entry, const std::string& what) const {
        throw ConfigError(text::key_message(source_, entry.line, entry.key, entry.value, what));
    }

    void read_entries(std::string_view text) {
        text::Lines lines(text);
        std::size_t line = 0;
        while (auto raw = next_line(lines, line)) {
            if (!raw->key)
                throw ConfigError(source_ + ":" + std::to_string(line) + ": expected 'key = value', found " +
                                  quoted(raw->value));
            Entry entry{line, std::string(*raw->key), std::string(raw->value)};
            bool known = false;
            for (std::string_view key : kKnownKeys) known = known || key == entry.key;
            if (!known) {
                std::string list;
                for (std::string_view key : kKnownKeys) list += (list.empty() ? "" : ", ") + std::string(key);
                const bool bom = entry.key.find("\xEF\xBB\xBF") != std::string::npos;
                fail(entry, std::string(bom ? "unknown key: it contains a UTF-8 byte order mark (EF BB BF), "
                                              "which is skipped only at the start of the file"
                                            : "unknown key" + did_you_mean(entry.key, kKnownKeys)) +
                                " (known keys: " + list + ")");
            }
            if (const auto previous = entries_.find(entry.key); previous != entries_.end())
                fail(entry, "duplicate key (first set on line " + std::to_string(previous->second.line) + ")");
            entries_.emplace(entry.key, entry);
        }
    }

    bool has(const std::string& key) const { return entries_.count(key) != 0; }

    const Entry& at(const std::string& key) const {
        const auto found = entries_.find(key);
        if (found == entries_.end()) throw ConfigError(source_ + ": key '" + key + "': missing (this key is required)");
        return found->second;
    }

    double number(const std::string& key) const {
        const Entry& entry = at(key);
        const auto value = parse_double(entry.value);
        if (!value) fail(entry, number_problem(entry.value));
        return *value;
    }

    static std::optional<double> parse_double(std::string_view text) {
        if (!text.empty() && text.front() == '+') text.remove_prefix(1);
        double value = 0.0;
        const auto [last, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || last != text.data() + text.size() || !std::isfinite(value))
            return std::nullopt;
        return value;
    }

    /// Why parse_double rejected text: out of range (1e-400, 1e400), or malformed.
    static std::string number_problem(std::string_view text) {
        if (!text.empty() && text.front() == '+') text.remove_prefix(1);
        double value = 0.0;
        const auto [last, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (!text.empty() && last == text.data() + text.size() && error == std::errc::result_out_of_range)
            return text::range_problem(text);
        return "malformed number";
    }

    double positive_number(const std::string& key) const {
        const double value = number(key);
        if (!(value > 0.0)) fail(at(key), "must be > 0");
        return value;
    }

    /// pide::layout::delay_grid(D, T) has a lag besides 0 only for D/T above about
    /// layout::kWholeTolerance = 1e-9; below it the controller's history of that delay
    /// has no lag (pide::Controller rejects an input history without one, and an outlet
    /// history without one would drop the state-delay integral).
    void check_history_lag(const std::string& key, double delay_s, double period_s, const char* history) const {
        const double ratio = delay_s / period_s;
        if (ratio >= 1.0 || pide::layout::delay_grid(delay_s, period_s).node_count >= 2) return;
        fail(at(key), key + " = " + three_significant(ratio) +
                          " periods is within pide::layout's whole-number tolerance (1e-9) of 0: the controller's " +
                          history + " would have no lag but 0; use a longer " + key + " or a shorter period");
    }

    /// feedback = state | outlet. Outlet feedback measures the outlet alone: the keys of the
    /// sensors along the plant are refused (not ignored), the period must fit the observer
    /// grid (pide/gains/observer_grid.hpp), and filter_tolerance is read. filter_tolerance
    /// with state feedback is refused likewise.
    void parse_feedback(Config& config) const {
        config.feedback = choice<pide::Feedback, 2>(
            "feedback", {{{"state", pide::Feedback::state}, {"outlet", pide::Feedback::outlet}}},
            pide::Feedback::state);
        if (config.feedback == pide::Feedback::state) {
            if (has("filter_tolerance"))
                fail(at("filter_tolerance"),
                     "applies to feedback = outlet only (the cut of its two filters); remove "
                     "it or set feedback = outlet");
            return;
        }
        const std::string outlet = "feedback = outlet (line " + std::to_string(at("feedback").line) + ")";
        if (has("sensors"))
            fail(at("sensors"), outlet +
                                    " measures the outlet y = u(1, t) alone, so the controller has no sensors "
                                    "along the plant: remove 'sensors' or set feedback = state");
        for (const char* key : {"reconstruction", "source_correction"})
            if (has(key))
                fail(at(key), outlet +
                                  " has no sensors along the plant: the transport reconstruction between them "
                                  "and its source-term correction do not exist; remove '" +
                                  std::string(key) + "' or set feedback = state");
        if (has("hold_midpoint"))
            fail(at("hold_midpoint"), outlet +
                                          " derives its filters from a discrete model of the held loop; "
                                          "hold_midpoint applies to the state-feedback law only: remove it or "
                                          "set feedback = state");
        if (has("filter_tolerance")) {
            config.filter_tolerance = number("filter_tolerance");
            if (!(config.filter_tolerance >= 0.0 && config.filter_tolerance < 1.0))
                fail(at("filter_tolerance"), "must be >= 0 and < 1");
        }
        const std::string problem = observer_grid_problem(config.period_s, config.input_delay_s, config.state_delay_s);
        if (!problem.empty()) fail(at("period"), problem);
    }

    std::size_t integer_at_least(const std::string& key, std::size_t minimum) const {
        return integer_in(key, minimum, std::numeric_limits<std::size_t>::max(), "");
    }

    /// A whole number in minimum .. maximum; `why` explains the maximum.
    std::size_t integer_in(const std::string& key, std::size_t minimum, std::size_t maximum,
                           std::string_view why) const {
        const Entry& entry = at(key);
        std::size_t value = 0;
        const std::string& text = entry.value;
        const auto [last, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool whole = !text.empty() && last == text.data() + text.size();
        if (whole && error == std::errc::result_out_of_range)
            fail(entry, maximum == std::numeric_limits<std::size_t>::max()
                            ? "out of range (larger than " + std::to_string(maximum) + ")"
                            : "out of range: must be <= " + std::to_string(maximum) + std::string(why));
        if (!whole || error != std::errc()) fail(entry, "malformed integer (a whole number is expected)");
        if (value < minimum) fail(entry, "must be >= " + std::to_string(minimum));
        if (value > maximum) fail(entry, "must be <= " + std::to_string(maximum) + std::string(why));
        return value;
    }

    template <typename Choice, std::size_t N>
    Choice choice(const std::string& key, const std::array<std::pair<std::string_view, Choice>, N>& options,
                  Choice fallback) const {
        if (!has(key)) return fallback;
        const Entry& entry = at(key);
        std::string list;
        for (const auto& [name, value] : options) {
            if (entry.value == name) return value;
            list += (list.empty() ? "" : ", ") + std::string(name);
        }
        fail(entry, "must be one of: " + list);
    }

    /// hold_midpoint = on needs every jump of the held input on a sample.
    void check_hold_midpoint(const Config& config) const {
        if (config.hold_midpoint != HoldMidpoint::on || config.hold_midpoint_active()) return;
        const double t = config.period_s;
        const std::string periods = "D1/T = " + three_significant(config.input_delay_s / t) +
                                    ", D2/T = " + three_significant(config.state_delay_s / t) + ", dy/T = " +
                                    three_significant(1.0 / (static_cast<double>(config.sensor_count - 1) * t));
        fail(at("hold_midpoint"),
             "needs D1, D2 (at least 2 periods) and the sensor spacing dy = 1/(sensors - 1) "
             "whole multiples of the period, with reconstruction on when dy > T (here " +
                 periods + "); use hold_midpoint = auto or off, or such a period");
    }

    void parse_choices(Config& config) const {
        std::array<std::pair<std::string_view, pide::Quadrature>, std::size(pide::kQuadratures)> rules;
        for (std::size_t i = 0; i < rules.size(); ++i)
            rules[i] = {pide::quadrature_name(pide::kQuadratures[i]), pide::kQuadratures[i]};
        config.quadrature = choice("quadrature", rules, pide::Quadrature::simpson_alt);
        config.scalar_is_double = choice<bool, 2>("scalar", {{{"float", false}, {"double", true}}}, false);
        config.reconstruction = choice<Reconstruction, 2>(
            "reconstruction", {{{"auto", Reconstruction::automatic}, {"off", Reconstruction::off}}},
            Reconstruction::automatic);
        config.source_correction = choice<bool, 2>("source_correction", {{{"on", true}, {"off", false}}}, true);
        config.hold_midpoint = choice<HoldMidpoint, 3>(
            "hold_midpoint",
            {{{"auto", HoldMidpoint::automatic}, {"on", HoldMidpoint::on}, {"off", HoldMidpoint::off}}},
            HoldMidpoint::automatic);
        config.allow_discontinuous_kernels =
            choice<bool, 2>("allow_discontinuous_kernels", {{{"true", true}, {"false", false}}}, false);
        if (has("namespace")) {
            config.name_space = at("namespace").value;
            check_namespace(at("namespace"));
        }
    }

    void check_namespace(const Entry& entry) const {
        if (const std::string problem = namespace_problem(entry.value); !problem.empty()) fail(entry, problem);
    }

    /// The header's scalar, for the settings pide::Controller stores as its Scalar.
    struct ScalarRange {
        std::string name;        ///< "float" or "double"
        double largest;          ///< largest finite magnitude
        double smallest_normal;  ///< smallest normal magnitude
        std::string largest_text, smallest_text;
    };

    ScalarRange scalar_range(const Config& config) const {
        if (config.scalar_is_double)
            return {"double", std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                    shortest_decimal(std::numeric_limits<double>::max()),
                    shortest_decimal(std::numeric_limits<double>::min())};
        return {"float", static_cast<double>(std::numeric_limits<float>::max()),
                static_cast<double>(std::numeric_limits<float>::min()),
                shortest_decimal(std::numeric_limits<float>::max()),
                shortest_decimal(std::numeric_limits<float>::min())};
    }

    /// "the header's scalar (line 7)" or "(the default)".
    std::string scalar_site() const {
        return "the header's scalar (" + (has("scalar") ? "line " + std::to_string(at("scalar").line) : "the default") +
               ")";
    }

    /// A saturation limit, sensor_range end or command_limit as the controller stores it (static_cast<Scalar>):
    /// finite at the scalar, and 0 or of at least the smallest normal magnitude
    /// (-4e-46 would be -0 as a float, clipping every input to 0).
    void check_limit(const Entry& entry, const char* name, double limit, const ScalarRange& range,
                     const char* stored = "the limits") const {
        const std::string what = std::string(name) + " = " + shortest_decimal(limit);
        if (std::fabs(limit) > range.largest)
            fail(entry, what + " is out of the range of " + range.name + " (magnitudes up to " + range.largest_text +
                            "), " + scalar_site() + ": pide::Controller stores " + stored + " as its Scalar");
        if (limit != 0.0 && std::fabs(limit) < range.smallest_normal)
            fail(entry, what + " is below the smallest normal " + range.name + " (" + range.smallest_text + "), " +
                            scalar_site() + ": it would be stored as 0 or a subnormal (pide::Controller stores " +
                            stored + " as its Scalar); use 0 or a value of larger magnitude");
    }

    /// The output filter's gain T/(tau + T), which pide::OutputStage stores as
    /// Scalar, must be a normal scalar: below, the filtered input never moves.
    void check_filter_gain(const Config& config) const {
        const double tau = config.output_filter_tau_s;
        if (tau == 0.0) return;
        const double gain = config.period_s / (tau + config.period_s);
        const ScalarRange range = scalar_range(config);
        if (!(gain >= range.smallest_normal))
            fail(at("output_filter_tau"), "the filter gain T/(tau + T) = " + shortest_decimal(gain) +
                                              " is below the smallest normal " + range.name + " (" +
                                              range.smallest_text + "), " + scalar_site() +
                                              ": the filtered input would never move");
    }

    /// 'lo, hi': two finite numbers, lo < hi.
    std::pair<double, double> ordered_pair(const Entry& entry) const {
        const std::size_t comma = entry.value.find(',');
        if (comma == std::string::npos) fail(entry, "expected two numbers 'lo, hi'");
        const std::string_view lo_text = trim(std::string_view(entry.value).substr(0, comma));
        const std::string_view hi_text = trim(std::string_view(entry.value).substr(comma + 1));
        const auto lo = parse_double(lo_text);
        const auto hi = parse_double(hi_text);
        if (!lo || !hi)
            fail(entry, number_problem(!lo ? lo_text : hi_text) + " (expected two finite numbers 'lo, hi')");
        if (!(*lo < *hi)) fail(entry, "needs lo < hi");
        return {*lo, *hi};
    }

    std::pair<double, double> saturation(const Config& config) const {
        const Entry& entry = at("saturation");
        const auto [lo, hi] = ordered_pair(entry);
        // The loop rests at U = 0 (u = 0 is the equilibrium the gains stabilize, and the
        // input history starts at 0): a range without 0 would clip the input at rest.
        if (lo > 0.0 || hi < 0.0)
            fail(entry,
                 "the range must contain 0 (lo <= 0 <= hi): the loop rests at U = 0, which this range "
                 "would clip to " +
                     shortest_decimal(lo > 0.0 ? lo : hi));
        const ScalarRange range = scalar_range(config);
        check_limit(entry, "lo", lo, range);
        check_limit(entry, "hi", hi, range);
        return {lo, hi};
    }

    /// The plausible samples [lo, hi]: a sample outside is a fault like NaN (held, flagged,
    /// never stored). It must contain 0, the plant's rest (u = 0 is the equilibrium the law
    /// drives the samples to), and both ends are stored at the header's scalar.
    std::pair<double, double> sensor_range(const Config& config) const {
        const Entry& entry = at("sensor_range");
        const auto [lo, hi] = ordered_pair(entry);
        if (lo > 0.0 || hi < 0.0)
            fail(entry,
                 "the range must contain 0 (lo <= 0 <= hi): the samples of the plant at rest are 0, "
                 "which this range would treat as faults");
        const ScalarRange range = scalar_range(config);
        check_limit(entry, "lo", lo, range, "the range");
        check_limit(entry, "hi", hi, range, "the range");
        return {lo, hi};
    }

    /// B > 0: the step flags a command |U_cmd| > B (kCommandOutOfRange), stored at the header's scalar.
    double command_limit(const Config& config) const {
        const Entry& entry = at("command_limit");
        const double limit = number("command_limit");
        if (!(limit > 0.0)) fail(entry, "must be > 0 (the flag rises when |U_cmd| > command_limit)");
        check_limit(entry, "command_limit", limit, scalar_range(config), "the bound");
        return limit;
    }

    std::filesystem::path resolve(const std::string& path) const { return resolve_table(source_, path); }

    std::string table_contents(const Entry& entry, Config& config) const {
        const std::filesystem::path path = resolve(entry.value);
        config.table_files.push_back(path);
        try {
            return read_text_file(path);
        } catch (const TableError& error) {
            fail(entry, std::string("unreadable table file: ") + error.what());
        }
    }

    void parse_plant(Config& config) const {
        if (has("c") && has("c_table"))
            fail(at("c_table"), "conflicts with key 'c' on line " + std::to_string(at("c").line));
        if (has("f") && has("f_table"))
            fail(at("f_table"), "conflicts with key 'f' on line " + std::to_string(at("f").line));
        if (has("c_table")) {
            const Entry& entry = at("c_table");
            const std::string contents = table_contents(entry, config);
            try {
                auto spline =
                    std::make_shared<const CubicSpline>(parse_c_table(contents, resolve(entry.value).string()));
                config.c = [spline](double x) { return (*spline)(x); };
            } catch (const TableError& error) {
                fail(entry, error.what());
            }
            config.c_text = entry.value;
            config.c_table_digest = fnv1a64(contents);
        } else {
            const Entry& entry = at("c");
            config.c = compile(entry, Variables::x);
            config.c_text = entry.value;
        }
        if (has("f_table")) {
            const Entry& entry = at("f_table");
            const std::string contents = table_contents(entry, config);
            try {
                auto spline =
                    std::make_shared<const BicubicSpline>(parse_f_table(contents, resolve(entry.value).string()));
                config.f = [spline](double x, double y) { return (*spline)(x, y); };
            } catch (const TableError& error) {
                fail(entry, error.what());
            }
            config.f_text = entry.value;
            config.f_table_digest = fnv1a64(contents);
        } else {
            const Entry& entry = at("f");
            const Expression expression = compile(entry, Variables::x_and_y);
            config.f = [expression](double x, double y) { return expression(x, y); };
            config.f_text = entry.value;
        }
    }

    Expression compile(const Entry& entry, Variables allowed) const {
        try {
            return Expression::compile(entry.value, allowed);
        } catch (const ExpressionError& error) {
            fail(entry, error.what());
        }
    }

    void validate_plant(const Config& config) const {
        const Entry& c_entry = has("c_table") ? at("c_table") : at("c");
        const Entry& f_entry = has("f_table") ? at("f_table") : at("f");
        double c_max = 0.0;
        for (std::size_t i = 0; i <= kDomainSamplesC; ++i) {
            const double x = static_cast<double>(i) / static_cast<double>(kDomainSamplesC);
            const double value = config.c(x);
            if (!std::isfinite(value))
                fail(c_entry,
                     "c is not finite at x = " + shortest_decimal(x) + " (value " + shortest_decimal(value) + ")");
            c_max = std::max(c_max, std::fabs(value));
        }
        for (std::size_t i = 0; i <= kDomainSamplesF; ++i) {
            const double x = static_cast<double>(i) / static_cast<double>(kDomainSamplesF);
            for (std::size_t j = i; j <= kDomainSamplesF; ++j) {
                const double y = static_cast<double>(j) / static_cast<double>(kDomainSamplesF);
                const double value = config.f(x, y);
                if (!std::isfinite(value))
                    fail(f_entry, "f is not finite at x = " + shortest_decimal(x) + ", y = " + shortest_decimal(y) +
                                      " (value " + shortest_decimal(value) + ")");
            }
        }
        if (config.allow_discontinuous_kernels) return;
        const double tolerance = kEndValueTolerance * std::max(1.0, c_max);
        for (const double x : {0.0, 1.0}) {
            const double value = config.c(x);
            if (std::fabs(value) > tolerance)
                fail(c_entry, "c(" + shortest_decimal(x) + ") = " + shortest_decimal(value) +
                                  ", but the kernels are continuous only when c(0) = c(1) = 0 (Assumption 1); "
                                  "set allow_discontinuous_kernels = true to accept it");
        }
    }

    std::string source_;
    std::map<std::string, Entry> entries_;
};

}  // namespace

Config parse_config(std::string_view text, std::string_view source_name) { return Parser(source_name).run(text); }

std::string read_config_file(const std::filesystem::path& path) {
    try {
        return read_text_file(path, FileKind::any);
    } catch (const TableError& error) {
        throw ConfigError(path.string() + ": " + error.what());
    }
}

Config load_config(const std::filesystem::path& path) { return parse_config(read_config_file(path), path.string()); }

std::vector<std::filesystem::path> named_table_files(std::string_view text, std::string_view source_name) {
    std::vector<std::filesystem::path> tables;
    text::Lines lines(text);
    std::size_t line = 0;
    while (auto raw = next_line(lines, line))
        if (raw->key && (*raw->key == "c_table" || *raw->key == "f_table") && !raw->value.empty())
            tables.push_back(resolve_table(source_name, std::string(raw->value)));
    return tables;
}

}  // namespace pide::gains
