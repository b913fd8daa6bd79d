#include "pide/host_sim/options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "pide/gains/expression.hpp"
#include "pide/gains/nearest_name.hpp"
#include "pide/plot/text_format.hpp"
#include "pide/sim/loop_setup.hpp"
#include "pide/sim/plant_grid.hpp"

namespace pide::host_sim {

namespace {

[[noreturn]] void fail(std::string_view option, std::string_view value, std::string_view why) {
    throw UsageError("option " + echoed(option) + ": value '" + echoed(value) + "': " + std::string(why));
}

bool utf8_continuation(char c) { return (static_cast<unsigned char>(c) & 0xc0) == 0x80; }

double parse_number(std::string_view option, std::string_view text) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc{} || ptr != end) fail(option, text, "not a number");
    if (!std::isfinite(value)) fail(option, text, "not a finite number");
    return value;
}

double parse_positive(std::string_view option, std::string_view text) {
    const double value = parse_number(option, text);
    if (!(value > 0.0)) fail(option, text, "must be > 0");
    return value;
}

/// A number in (low, high].
double parse_in_range(std::string_view option, std::string_view text, double low, double high) {
    const double value = parse_number(option, text);
    if (!(value > low) || !(value <= high))
        fail(option, text,
             "must be > " + pide::plot::compact_number(low) + " and at most " + pide::plot::compact_number(high));
    return value;
}

std::uint64_t parse_unsigned(std::string_view option, std::string_view text) {
    std::uint64_t value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc{} || ptr != end) fail(option, text, "not a non-negative integer");
    return value;
}

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

/// message with every '...' quotation (a token the compiler echoes) cut as echoed() does.
std::string quotes_echoed(const std::string& message) {
    std::string out;
    std::size_t from = 0;
    while (true) {
        const auto open = message.find('\'', from);
        const auto close = open == std::string::npos ? open : message.find('\'', open + 1);
        if (close == std::string::npos) break;
        out += message.substr(from, open + 1 - from) +
               echoed(std::string_view(message).substr(open + 1, close - open - 1)) + "'";
        from = close + 1;
    }
    return out + message.substr(from);
}

/// The compiler's message about the text in x (s_as_x) in terms of s: the allowed
/// variables, and the token 's' where the compiler saw the x it became.
std::string message_in_s(const pide::gains::ExpressionError& error, std::string_view original) {
    std::string message = error.message();
    const auto replace = [&message](std::string_view from, std::string_view to) {
        if (const auto at = message.find(from); at != std::string::npos) message.replace(at, from.size(), to);
    };
    replace("(allowed: x, pi, e)", "(allowed: s, pi, e)");
    const std::size_t at = error.column() - 1;
    const bool token_is_s = at < original.size() && original[at] == 's' &&
                            (at + 1 == original.size() || !name_char(original[at + 1])) &&
                            (at == 0 || !name_char(original[at - 1]));
    if (token_is_s) replace("'x'", "'s'");
    return message;
}

/// The expression in s, as the same text in x (columns unchanged); x itself is refused.
std::string s_as_x(std::string_view text) {
    std::string out(text);
    std::size_t i = 0;
    while (i < out.size()) {
        if (std::isdigit(static_cast<unsigned char>(out[i])) || out[i] == '.') {
            while (i < out.size() && (std::isdigit(static_cast<unsigned char>(out[i])) || out[i] == '.')) ++i;
            if (i < out.size() && (out[i] == 'e' || out[i] == 'E')) {
                ++i;
                if (i < out.size() && (out[i] == '+' || out[i] == '-')) ++i;
            }
        } else if (name_start(out[i])) {
            const std::size_t begin = i;
            while (i < out.size() && name_char(out[i])) ++i;
            const std::string_view name = std::string_view(out).substr(begin, i - begin);
            if (name == "x") throw pide::gains::ExpressionError(begin + 1, "unknown variable 'x' (allowed: s, pi, e)");
            if (name == "s") out[begin] = 'x';
        } else {
            ++i;
        }
    }
    return out;
}

pide::gains::Expression parse_expression(std::string_view option, std::string_view text, bool in_s) {
    try {
        return pide::gains::Expression::compile(in_s ? s_as_x(text) : std::string(text), pide::gains::Variables::x);
    } catch (const pide::gains::ExpressionError& e) {
        fail(option, text,
             "column " + std::to_string(e.column()) + ": " + quotes_echoed(in_s ? message_in_s(e, text) : e.message()));
    }
}

enum class Flag {
    config,
    scenario,
    out,
    t_end,
    d1_true,
    d2_true,
    plant_grid,
    seed,
    configs,
    d1_offsets,
    d2_offsets,
    periods,
    u0,
    v0,
    p0,
    faults,
    noise,
    pil,
    cpu_hz,
    pil_timeout,
    pil_images
};

const std::map<std::string_view, Flag>& valued_options() {
    static const std::map<std::string_view, Flag> table{{"--config", Flag::config},
                                                        {"--scenario", Flag::scenario},
                                                        {"--out", Flag::out},
                                                        {"--t-end", Flag::t_end},
                                                        {"--d1-true", Flag::d1_true},
                                                        {"--d2-true", Flag::d2_true},
                                                        {"--plant-grid", Flag::plant_grid},
                                                        {"--seed", Flag::seed},
                                                        {"--configs", Flag::configs},
                                                        {"--d1-offsets", Flag::d1_offsets},
                                                        {"--d2-offsets", Flag::d2_offsets},
                                                        {"--periods", Flag::periods},
                                                        {"--u0", Flag::u0},
                                                        {"--v0", Flag::v0},
                                                        {"--p0", Flag::p0},
                                                        {"--faults", Flag::faults},
                                                        {"--noise", Flag::noise},
                                                        {"--pil", Flag::pil},
                                                        {"--cpu-hz", Flag::cpu_hz},
                                                        {"--pil-timeout", Flag::pil_timeout},
                                                        {"--pil-images", Flag::pil_images}};
    return table;
}

const std::map<std::string_view, Mode>& mode_options() {
    static const std::map<std::string_view, Mode> table{
        {"--paper", Mode::paper}, {"--verify", Mode::verify}, {"--sweep", Mode::sweep},    {"--repair", Mode::repair},
        {"--help", Mode::help},   {"-h", Mode::help},         {"--version", Mode::version}};
    return table;
}

std::string_view mode_name(Mode mode) {
    switch (mode) {
    case Mode::run: return "a single run (--scenario)";
    case Mode::paper: return "--paper";
    case Mode::verify: return "--verify";
    case Mode::sweep: return "--sweep";
    case Mode::repair: return "--repair";
    case Mode::help: return "--help";
    case Mode::version: return "--version";
    }
    return "?";
}

/// Which options each mode accepts.
bool accepts(Mode mode, Flag flag) {
    switch (mode) {
    case Mode::run:
        return flag != Flag::configs && flag != Flag::d1_offsets && flag != Flag::d2_offsets && flag != Flag::periods &&
               flag != Flag::pil_images;
    case Mode::paper: return flag == Flag::out || flag == Flag::configs || flag == Flag::pil_images;
    case Mode::repair: return flag == Flag::out;
    case Mode::verify:
        return flag == Flag::config || flag == Flag::t_end || flag == Flag::plant_grid || flag == Flag::seed;
    case Mode::sweep:
        return flag == Flag::config || flag == Flag::out || flag == Flag::d1_offsets || flag == Flag::d2_offsets ||
               flag == Flag::periods || flag == Flag::t_end || flag == Flag::seed;
    case Mode::help:
    case Mode::version: return false;
    }
    return false;
}

pide::sim::Scenario parse_scenario(std::string_view text) {
    const auto& all = pide::sim::kScenarios;
    std::string expected;
    for (std::size_t i = 0; i < std::size(all); ++i) {
        if (text == all[i].word) return all[i].scenario;
        expected += (i == 0 ? "" : i + 1 == std::size(all) ? " or " : ", ") + std::string(all[i].word);
    }
    fail("--scenario", text, "expected " + expected);
}

}  // namespace

std::string echoed(std::string_view value) {
    if (value.size() <= kEchoLength) return std::string(value);
    constexpr std::string_view gap = "...";
    std::size_t head = (kEchoLength - gap.size()) / 2;
    std::size_t tail_start = value.size() - (kEchoLength - gap.size() - head);
    while (head > 0 && utf8_continuation(value[head])) --head;
    while (tail_start < value.size() && utf8_continuation(value[tail_start])) ++tail_start;
    return std::string(value.substr(0, head)) + std::string(gap) + std::string(value.substr(tail_start));
}

std::vector<double> parse_range(std::string_view option, std::string_view text) {
    const auto first_colon = text.find(':');
    const auto second_colon = first_colon == std::string_view::npos ? first_colon : text.find(':', first_colon + 1);
    if (second_colon == std::string_view::npos || text.find(':', second_colon + 1) != std::string_view::npos) {
        fail(option, text, "expected first:last:count");
    }
    const double first = parse_number(option, text.substr(0, first_colon));
    const double last = parse_number(option, text.substr(first_colon + 1, second_colon - first_colon - 1));
    const std::uint64_t count = parse_unsigned(option, text.substr(second_colon + 1));
    if (count < 1 || count > 1000) fail(option, text, "count must be between 1 and 1000");
    if (count == 1 && first != last) fail(option, text, "a count of 1 needs first == last");
    std::vector<double> values;
    for (std::uint64_t k = 0; k < count; ++k) {
        values.push_back(count == 1 ? first
                                    : first + (last - first) * static_cast<double>(k) / static_cast<double>(count - 1));
    }
    return values;
}

std::vector<double> parse_positive_list(std::string_view option, std::string_view text) {
    std::vector<double> values;
    std::size_t begin = 0;
    while (true) {
        const auto comma = text.find(',', begin);
        const std::string_view item = text.substr(begin, comma == std::string_view::npos ? text.npos : comma - begin);
        if (item.empty()) fail(option, text, "empty list entry");
        values.push_back(parse_positive(option, item));
        if (comma == std::string_view::npos) break;
        begin = comma + 1;
    }
    return values;
}

Options parse_options(std::span<const std::string_view> args) {
    Options options;
    std::optional<std::string_view> mode_flag;
    std::vector<std::pair<Flag, std::string_view>> given;
    std::set<std::string_view> seen;
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string_view arg = args[i];
        std::optional<std::string_view> inline_value;
        if (const auto eq = arg.find('='); arg.starts_with("--") && eq != std::string_view::npos) {
            inline_value = arg.substr(eq + 1);
            arg = arg.substr(0, eq);
        }
        if (const auto m = mode_options().find(arg); m != mode_options().end()) {
            if (inline_value) fail(arg, *inline_value, "this option takes no value");
            if (mode_flag && *mode_flag != arg) {
                throw UsageError("option " + std::string(arg) + ": cannot be combined with " + std::string(*mode_flag));
            }
            mode_flag = arg;
            options.mode = m->second;
            continue;
        }
        const auto v = valued_options().find(arg);
        if (v == valued_options().end()) {
            std::vector<std::string_view> known;
            for (const auto& entry : valued_options()) known.push_back(entry.first);
            for (const auto& entry : mode_options()) known.push_back(entry.first);
            throw UsageError("unknown option '" + echoed(args[i]) + "'" + pide::gains::did_you_mean(arg, known) +
                             " (see host_sim --help)");
        }
        if (!seen.insert(arg).second) throw UsageError("option " + std::string(arg) + ": given more than once");
        std::string_view value;
        if (inline_value) {
            value = *inline_value;
        } else {
            if (i + 1 >= args.size()) throw UsageError("option " + std::string(arg) + ": missing value");
            value = args[++i];
        }
        given.emplace_back(v->second, value);
    }
    if (options.mode == Mode::help || options.mode == Mode::version) return options;
    if (!mode_flag && given.empty()) throw UsageError("no options given (see host_sim --help)");

    for (const auto& [flag, value] : given) {
        const auto name = std::find_if(valued_options().begin(), valued_options().end(), [f = flag](const auto& entry) {
                              return entry.second == f;
                          })->first;
        if (!accepts(options.mode, flag)) {
            throw UsageError("option " + std::string(name) + ": not used by " + std::string(mode_name(options.mode)));
        }
        switch (flag) {
        case Flag::config: options.config = std::string(value); break;
        case Flag::out: options.out = std::string(value); break;
        case Flag::configs: options.configs_dir = std::string(value); break;
        case Flag::scenario: options.scenario = parse_scenario(value); break;
        case Flag::t_end: options.t_end_s = parse_in_range(name, value, 0.0, kMaxTEnd); break;
        case Flag::d1_true: options.d1_true_s = parse_in_range(name, value, 0.0, pide::sim::kMaxTrueDelay); break;
        case Flag::d2_true:
            options.d2_true_s = parse_in_range(name, value, 0.0, pide::sim::kMaxTrueDelay);
            if (*options.d2_true_s * static_cast<double>(pide::sim::kMaxPlantGrid) < 1.0)
                fail(name, value,
                     "must be at least 1/" + std::to_string(pide::sim::kMaxPlantGrid) +
                         " (one step of the finest plant grid)");
            break;
        case Flag::plant_grid: {
            const std::uint64_t grid = parse_unsigned(name, value);
            if (grid < 2 || grid > pide::sim::kMaxPlantGrid)
                fail(name, value, "must be between 2 and " + std::to_string(pide::sim::kMaxPlantGrid));
            options.plant_grid = static_cast<std::size_t>(grid);
            break;
        }
        case Flag::seed: options.seed = parse_unsigned(name, value); break;
        case Flag::d1_offsets: options.d1_offsets_s = parse_range(name, value); break;
        case Flag::d2_offsets: options.d2_offsets_s = parse_range(name, value); break;
        case Flag::periods: options.periods_s = parse_positive_list(name, value); break;
        case Flag::u0: options.u0 = {std::string(value), parse_expression(name, value, false)}; break;
        case Flag::v0: options.v0 = {std::string(value), parse_expression(name, value, true)}; break;
        case Flag::p0: options.p0 = {std::string(value), parse_expression(name, value, true)}; break;
        case Flag::faults: options.faults = parse_fault_spec(value); break;
        case Flag::noise: {
            const double sigma = parse_number(name, value);
            if (!(sigma >= 0.0) || !(sigma <= pide::sim::kMaxNoiseSigma))
                fail(name, value,
                     "the standard deviation must be >= 0 and at most " +
                         pide::plot::compact_number(pide::sim::kMaxNoiseSigma));
            options.noise_sigma = sigma;
            break;
        }
        case Flag::pil: options.pil_command = std::string(value); break;
        case Flag::cpu_hz: options.cpu_hz = parse_in_range(name, value, 0.0, kMaxCpuHz); break;
        case Flag::pil_timeout: options.pil_timeout_s = parse_in_range(name, value, 0.0, kMaxPilTimeout); break;
        case Flag::pil_images: options.pil_images_dir = std::string(value); break;
        }
        if ((flag == Flag::config || flag == Flag::out || flag == Flag::configs || flag == Flag::pil ||
             flag == Flag::pil_images) &&
            value.empty()) {
            fail(name, value, "must not be empty");
        }
    }
    const auto require = [&](Flag flag, std::string_view name) {
        const bool present = std::any_of(given.begin(), given.end(), [flag](const auto& g) { return g.first == flag; });
        if (!present) throw UsageError(std::string(mode_name(options.mode)) + " needs option " + std::string(name));
    };
    switch (options.mode) {
    case Mode::run:
        require(Flag::config, "--config");
        require(Flag::scenario, "--scenario");
        require(Flag::out, "--out");
        if (options.faults && options.scenario != pide::sim::Scenario::compensated)
            throw UsageError(
                "option --faults: needs --scenario compensated (the firmware controller sees the "
                "faults; the " +
                std::string(pide::sim::scenario_names(options.scenario).description) + " has no fault handling)");
        if (options.noise_sigma && options.scenario != pide::sim::Scenario::compensated)
            throw UsageError(
                "option --noise: needs --scenario compensated (the noise is on the outlet sample "
                "the firmware controller sees)");
        if (options.seed && !options.noise_sigma)
            throw UsageError("option --seed: a single run uses it for --noise only; give --noise SIGMA too");
        if (options.pil_command && options.scenario != pide::sim::Scenario::compensated)
            throw UsageError("option --pil: needs --scenario compensated (the target runs the firmware controller)");
        if ((options.cpu_hz || options.pil_timeout_s) && !options.pil_command)
            throw UsageError(std::string("option ") + (options.cpu_hz ? "--cpu-hz" : "--pil-timeout") +
                             ": used with --pil COMMAND only");
        break;
    case Mode::paper:
    case Mode::repair: require(Flag::out, "--out"); break;
    case Mode::verify: require(Flag::config, "--config"); break;
    case Mode::sweep:
        require(Flag::config, "--config");
        require(Flag::out, "--out");
        break;
    case Mode::help:
    case Mode::version: break;
    }
    return options;
}

std::string usage_text() {
    return R"(usage:
  host_sim --config FILE --scenario open|nominal|compensated --out DIR
           [--t-end T] [--d1-true X] [--d2-true Y] [--plant-grid N]
           [--u0 EXPR] [--v0 EXPR] [--p0 EXPR] [--faults SPEC] [--noise SIGMA [--seed S]]
           [--pil COMMAND [--cpu-hz HZ] [--pil-timeout S]]
      one closed-loop run: DIR/trace.csv, field.csv, summary.txt and the plots
      field_map.svg, field_surface.svg, norm.svg, input.svg
      initial data (expressions as in configuration files; X, Y the true delays):
        --u0  u(x, 0) in x                         default sin(2*pi*x)
        --v0  U(tau) = v0(1 + tau/X), v0 in s      default 0.02*sin(pi*s)
        --p0  u(1, tau) = p0(1 + tau/Y), p0 in s   default cos(3*pi*s/2)
      --faults (compensated only): faults on the samples the controller sees,
        items separated by ';' (sensors: 0 .. M-1 or outlet; lists 0-9+outlet):
        nan:sensors=LIST,t=T,steps=N              NaN for N samples
        stuck:sensors=LIST,t=T[,value=V][,duration=D]  holds V or the reading at t
        dropout:t=T,duration=D                    NaN on the outlet over [t, t+D)
        spike:sensors=LIST,t=T,value=V            reads V at the one sample at t
      --noise (compensated only): Gaussian noise of standard deviation SIGMA
        (0 .. 1000) on the outlet sample the controller sees (and the reference
        observer of outlet feedback), before any fault; --seed S (default 1)
        gives the same noise on every platform
      a feedback = outlet configuration runs the outlet controller on y = u(1,t)
        alone, with an explicit observer beside it: trace.csv gains e_norm
      --pil COMMAND (compensated only): processor-in-the-loop, the controller
        on the target: COMMAND (run by /bin/sh -c, e.g. qemu-system-arm ...
        -icount shift=7 -kernel IMAGE.elf) speaks firmware/include/pide/
        pil_protocol.hpp on its stdin/stdout; trace.csv gains instructions,
        summary.txt the counts and the CPU load at --cpu-hz HZ (default 168e6);
        exit 3 when a step needs more instructions than period x HZ;
        --pil-timeout S (default 10): the longest wait for one reply
  host_sim --paper --out DIR [--configs DIR] [--pil-images DIR]
      the paper's experiment set (configs paper_case_i.conf, paper_case_ii.conf,
      paper_case_i_outlet.conf, paper_case_ii_outlet.conf; default ./configs if it
      holds all four, else the installed share/pide/configs), one folder per run
      and DIR/index.html; --pil-images DIR: the section "On the target" runs case (i)
      in PIL with DIR's pide_paper_case_i_pil.elf, pide_paper_case_i_outlet_pil.elf under
      qemu-system-arm (skipped, with a note, without them)
  host_sim --verify --config FILE [--t-end T] [--plant-grid N] [--seed S]
      (--seed: the random initial data of the power iteration; default 1)
      growth per unit time of the sampled closed loop (power iteration over
      windows of 5 time units; --t-end: horizon, default max(60, the minimum),
      at least 3 t_F and 8 windows); exit 0 when accepted, 3 when not below 1
      with margin, 4 when the last windows disagree (inconclusive)
  host_sim --sweep --config FILE --out DIR [--d1-offsets a:b:n] [--d2-offsets a:b:n]
           [--periods p1,p2,...] [--t-end T] [--seed S]
      growth rate over true-delay offsets: DIR/sweep.csv and sweep*.svg
  host_sim --repair --out DIR
      only finish the commit of a killed host_sim in DIR (DIR/.host_sim-journal)
      and remove its scratch folders; every mode that writes DIR does this first
  host_sim --help | --version
exit status: 0 ok, 2 usage, configuration or output error, 3 verification
rejected or numerical failure, 4 verification inconclusive, 1 any other failure
)";
}

}  // namespace pide::host_sim
