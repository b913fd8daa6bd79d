#include "pide/host_sim/options.hpp"

#include <algorithm>

#include "pide/gains/nearest_name.hpp"
#include "pide/sim/loop_setup.hpp"

namespace pide::host_sim {

namespace {

/// How a mode uses an option: not at all, required, optional, or optional inside the
/// brackets of the optional option before it in the synopsis ("[--noise SIGMA [--seed S]]").
enum class Use : unsigned char { none, required, optional, nested };

/// An option's use by each mode that takes options.
struct ModeUses {
    Use run = Use::none;
    Use paper = Use::none;
    Use verify = Use::none;
    Use sweep = Use::none;
    Use repair = Use::none;
};

/// Checks value (the text after the option, name the option as given) and stores it.
using Setter = void (*)(Options& options, std::string_view name, std::string_view value);

/// One option that takes a value: the parser, the modes, the synopsis and --help read it.
struct OptionRow {
    std::string_view flag;
    std::string_view value_name;  ///< in the synopsis and the option list
    Setter set;
    ModeUses uses;
    std::string_view help;  ///< lines of the option list, '\n' between them
};

std::string non_empty(std::string_view name, std::string_view value) {
    if (value.empty()) fail_value(name, value, "must not be empty");
    return std::string(value);
}

constexpr Use kRequired = Use::required, kOptional = Use::optional, kNested = Use::nested;

// In synopsis order; the required options of a mode come before its optional ones.
constexpr OptionRow kOptionRows[] = {
    {"--config",
     "FILE",
     [](Options& o, std::string_view n, std::string_view v) { o.config = non_empty(n, v); },
     {.run = kRequired, .verify = kRequired, .sweep = kRequired},
     "the plant and controller configuration"},
    {"--scenario",
     "open|nominal|compensated",
     [](Options& o, std::string_view, std::string_view v) { o.scenario = parse_scenario(v); },
     {.run = kRequired},
     "open: U = 0; nominal: the delay-free backstepping law; compensated: the\n"
     "delay-compensated law (the firmware controller)"},
    {"--out",
     "DIR",
     [](Options& o, std::string_view n, std::string_view v) { o.out = non_empty(n, v); },
     {.run = kRequired, .paper = kRequired, .sweep = kRequired, .repair = kRequired},
     "the output folder"},
    {"--configs",
     "DIR",
     [](Options& o, std::string_view n, std::string_view v) { o.configs_dir = non_empty(n, v); },
     {.paper = kOptional},
     "where --paper finds its four configurations"},
    {"--pil-images",
     "DIR",
     [](Options& o, std::string_view n, std::string_view v) { o.pil_images_dir = non_empty(n, v); },
     {.paper = kOptional},
     "the folder of the PIL images of the section \"On the target\""},
    {"--d1-offsets",
     "a:b:n",
     [](Options& o, std::string_view n, std::string_view v) { o.d1_offsets_s = parse_range(n, v); },
     {.sweep = kOptional},
     "n (1 .. 1000) offsets of the true D1 from a to b (default -0.2:0.2:5)"},
    {"--d2-offsets",
     "a:b:n",
     [](Options& o, std::string_view n, std::string_view v) { o.d2_offsets_s = parse_range(n, v); },
     {.sweep = kOptional},
     "the same for D2"},
    {"--periods",
     "p1,p2,...",
     [](Options& o, std::string_view n, std::string_view v) { o.periods_s = parse_positive_list(n, v); },
     {.sweep = kOptional},
     "the controller periods of the sweep (default the configuration's)"},
    {"--t-end",
     "T",
     [](Options& o, std::string_view n, std::string_view v) { o.t_end_s = parse_in_range(n, v, 0.0, kMaxTEnd); },
     {.run = kOptional, .verify = kOptional, .sweep = kOptional},
     "simulated time [s], at most 1e5; a run: default 12 open or nominal, 30\n"
     "compensated, at least max(0.1, 2 T)"},
    {"--d1-true",
     "X",
     [](Options& o, std::string_view n, std::string_view v) {
         o.d1_true_s = parse_in_range(n, v, 0.0, pide::sim::kMaxTrueDelay);
     },
     {.run = kOptional},
     "the plant's input delay, (0, 1e4]; default the configuration's, which the\n"
     "controller keeps"},
    {"--d2-true",
     "Y",
     [](Options& o, std::string_view n, std::string_view v) { o.d2_true_s = parse_true_d2(n, v); },
     {.run = kOptional},
     "the plant's state delay, [1/16000, 1e4]; default the configuration's"},
    {"--plant-grid",
     "N",
     [](Options& o, std::string_view n, std::string_view v) { o.plant_grid = parse_plant_grid(n, v); },
     {.run = kOptional, .verify = kOptional},
     "plant intervals (2 .. 16000; default the smallest usable grid of 400 or more)"},
    {"--u0",
     "EXPR",
     [](Options& o, std::string_view n, std::string_view v) {
         o.u0 = {std::string(v), parse_expression(n, v, false)};
     },
     {.run = kOptional},
     "u(x, 0) in x                         default sin(2*pi*x)"},
    {"--v0",
     "EXPR",
     [](Options& o, std::string_view n, std::string_view v) {
         o.v0 = {std::string(v), parse_expression(n, v, true)};
     },
     {.run = kOptional},
     "U(tau) = v0(1 + tau/X), v0 in s      default 0.02*sin(pi*s)"},
    {"--p0",
     "EXPR",
     [](Options& o, std::string_view n, std::string_view v) {
         o.p0 = {std::string(v), parse_expression(n, v, true)};
     },
     {.run = kOptional},
     "u(1, tau) = p0(1 + tau/Y), p0 in s   default cos(3*pi*s/2)\n"
     "(initial data: expressions as in configuration files; X, Y the true delays)"},
    {"--faults",
     "SPEC",
     [](Options& o, std::string_view, std::string_view v) { o.faults = parse_fault_spec(v); },
     {.run = kOptional},
     "compensated only: faults on the samples the controller sees, items\n"
     "separated by ';' (sensors: 0 .. M-1 or outlet; lists 0-9+outlet):\n"
     "  nan:sensors=LIST,t=T,steps=N              NaN for N samples\n"
     "  stuck:sensors=LIST,t=T[,value=V][,duration=D]  holds V or the reading at t\n"
     "  dropout:t=T,duration=D                    NaN on the outlet over [t, t+D)\n"
     "  spike:sensors=LIST,t=T,value=V            reads V at the one sample at t"},
    {"--noise",
     "SIGMA",
     [](Options& o, std::string_view n, std::string_view v) { o.noise_sigma = parse_noise_sigma(n, v); },
     {.run = kOptional},
     "compensated only: Gaussian noise of standard deviation SIGMA (0 .. 1000)\n"
     "on the outlet sample the controller sees (and the reference observer of\n"
     "outlet feedback), before any fault"},
    {"--seed",
     "S",
     [](Options& o, std::string_view n, std::string_view v) { o.seed = parse_unsigned(n, v); },
     {.run = kNested, .verify = kOptional, .sweep = kOptional},
     "default 1; a run: the seed of --noise (needs it), the same noise on every\n"
     "platform; --verify, --sweep: the random initial data of the power iteration"},
    {"--pil",
     "COMMAND",
     [](Options& o, std::string_view n, std::string_view v) { o.pil_command = non_empty(n, v); },
     {.run = kOptional},
     "compensated only: processor-in-the-loop, the controller on the target:\n"
     "COMMAND (run by /bin/sh -c, e.g. qemu-system-arm ... -icount shift=7\n"
     "-kernel IMAGE.elf) speaks firmware/include/pide/pil_protocol.hpp on its\n"
     "stdin/stdout; trace.csv gains instructions, summary.txt the counts and\n"
     "the CPU load at --cpu-hz HZ; exit 3 when a step needs more instructions than period x HZ"},
    {"--cpu-hz",
     "HZ",
     [](Options& o, std::string_view n, std::string_view v) { o.cpu_hz = parse_in_range(n, v, 0.0, kMaxCpuHz); },
     {.run = kNested},
     "the target's clock (default 168e6)"},
    {"--pil-timeout",
     "S",
     [](Options& o, std::string_view n, std::string_view v) {
         o.pil_timeout_s = parse_in_range(n, v, 0.0, kMaxPilTimeout);
     },
     {.run = kNested},
     "the longest wait for one reply [s] (default 10)"},
};

/// A mode: its flag ("" for a single run), its name in messages, its paragraph in --help.
struct ModeRow {
    Mode mode;
    std::string_view flag;
    std::string_view name;
    std::string_view help;  ///< lines under the synopsis, '\n' between them; none: no synopsis of its own
};

constexpr ModeRow kModeRows[] = {
    {Mode::run, "", "a single run (--scenario)",
     "one closed-loop run: DIR/trace.csv, field.csv, summary.txt and the plots\n"
     "field_map.svg, field_surface.svg, norm.svg, input.svg\n"
     "a feedback = outlet configuration runs the outlet controller on y = u(1,t)\n"
     "  alone, with an explicit observer beside it: trace.csv gains e_norm"},
    {Mode::paper, "--paper", "--paper",
     "the paper's experiment set (configs paper_case_i.conf, paper_case_ii.conf,\n"
     "paper_case_i_outlet.conf, paper_case_ii_outlet.conf; default ./configs if it\n"
     "holds all four, else the installed share/pide/configs), one folder per run\n"
     "and DIR/index.html; --pil-images DIR: the section \"On the target\" runs case (i)\n"
     "in PIL with DIR's pide_paper_case_i_pil.elf, pide_paper_case_i_outlet_pil.elf under\n"
     "qemu-system-arm (skipped, with a note, without them)"},
    {Mode::verify, "--verify", "--verify",
     "growth per unit time of the sampled closed loop (power iteration over\n"
     "windows of 5 time units; --t-end: horizon, default max(60, the minimum),\n"
     "at least 3 t_F and 8 windows); exit 0 when accepted, 3 when not below 1\n"
     "with margin, 4 when the last windows disagree (inconclusive)"},
    {Mode::sweep, "--sweep", "--sweep", "growth rate over true-delay offsets: DIR/sweep.csv and sweep*.svg"},
    {Mode::repair, "--repair", "--repair",
     "only finish the commit of a killed host_sim in DIR (DIR/.host_sim-journal)\n"
     "and remove its scratch folders; every mode that writes DIR does this first"},
    {Mode::help, "--help", "--help", ""},
    {Mode::help, "-h", "--help", ""},
    {Mode::version, "--version", "--version", ""},
};

Use use_in(const OptionRow& row, Mode mode) {
    switch (mode) {
    case Mode::run: return row.uses.run;
    case Mode::paper: return row.uses.paper;
    case Mode::verify: return row.uses.verify;
    case Mode::sweep: return row.uses.sweep;
    case Mode::repair: return row.uses.repair;
    case Mode::help:
    case Mode::version: return Use::none;
    }
    return Use::none;
}

const OptionRow* find_option(std::string_view flag) {
    for (const OptionRow& row : kOptionRows)
        if (row.flag == flag) return &row;
    return nullptr;
}

const ModeRow* find_mode(std::string_view flag) {
    for (const ModeRow& row : kModeRows)
        if (!row.flag.empty() && row.flag == flag) return &row;
    return nullptr;
}

std::string_view mode_name(Mode mode) {
    for (const ModeRow& row : kModeRows)
        if (row.mode == mode) return row.name;
    return "?";
}

/// The options and modes, for the suggestion of an unknown option.
std::vector<std::string_view> known_flags() {
    std::vector<std::string_view> options, modes;
    for (const OptionRow& row : kOptionRows) options.push_back(row.flag);
    for (const ModeRow& row : kModeRows)
        if (!row.flag.empty()) modes.push_back(row.flag);
    std::sort(options.begin(), options.end());
    std::sort(modes.begin(), modes.end());
    options.insert(options.end(), modes.begin(), modes.end());
    return options;
}

/// The command line read: the mode, and each valued option with its text, in order.
struct ScannedArguments {
    Mode mode = Mode::run;
    std::optional<std::string_view> mode_flag;
    std::vector<std::pair<const OptionRow*, std::string_view>> given;
};

/// Reads flags and values, refusing unknown, repeated and valueless options and two modes.
ScannedArguments scan_arguments(std::span<const std::string_view> args) {
    ScannedArguments scanned;
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string_view arg = args[i];
        std::optional<std::string_view> inline_value;
        if (const auto eq = arg.find('='); arg.starts_with("--") && eq != std::string_view::npos) {
            inline_value = arg.substr(eq + 1);
            arg = arg.substr(0, eq);
        }
        if (const ModeRow* m = find_mode(arg)) {
            if (inline_value) fail_value(arg, *inline_value, "this option takes no value");
            if (scanned.mode_flag && *scanned.mode_flag != arg) {
                throw UsageError("option " + std::string(arg) + ": cannot be combined with " +
                                 std::string(*scanned.mode_flag));
            }
            scanned.mode_flag = arg;
            scanned.mode = m->mode;
            continue;
        }
        const OptionRow* row = find_option(arg);
        if (!row) {
            const std::vector<std::string_view> known = known_flags();
            throw UsageError("unknown option '" + echoed(args[i]) + "'" + pide::gains::did_you_mean(arg, known) +
                             " (see host_sim --help)");
        }
        for (const auto& [earlier, value] : scanned.given)
            if (earlier == row) throw UsageError("option " + std::string(arg) + ": given more than once");
        if (!inline_value && i + 1 >= args.size()) throw UsageError("option " + std::string(arg) + ": missing value");
        scanned.given.emplace_back(row, inline_value ? *inline_value : args[++i]);
    }
    return scanned;
}

/// The combinations a single run refuses, which the table's modes do not express.
void check_run_combinations(const Options& options) {
    const bool compensated = options.scenario == pide::sim::Scenario::compensated;
    if (options.faults && !compensated)
        throw UsageError(
            "option --faults: needs --scenario compensated (the firmware controller sees the "
            "faults; the " +
            std::string(pide::sim::scenario_names(options.scenario).description) + " has no fault handling)");
    if (options.noise_sigma && !compensated)
        throw UsageError(
            "option --noise: needs --scenario compensated (the noise is on the outlet sample "
            "the firmware controller sees)");
    if (options.seed && !options.noise_sigma)
        throw UsageError("option --seed: a single run uses it for --noise only; give --noise SIGMA too");
    if (options.pil_command && !compensated)
        throw UsageError("option --pil: needs --scenario compensated (the target runs the firmware controller)");
    if ((options.cpu_hz || options.pil_timeout_s) && !options.pil_command)
        throw UsageError(std::string("option ") + (options.cpu_hz ? "--cpu-hz" : "--pil-timeout") +
                         ": used with --pil COMMAND only");
}

/// "--flag VALUE" of a synopsis or the option list.
std::string flag_and_value(const OptionRow& row) { return std::string(row.flag) + " " + std::string(row.value_name); }

/// The synopsis of a mode: "host_sim", its flag, its required options, then its optional ones
/// in brackets, wrapped before a bracket (continuation lines start with '[').
std::string synopsis(const ModeRow& mode) {
    std::string required = "host_sim";
    if (!mode.flag.empty()) required.append(" ").append(mode.flag);
    std::vector<std::string> optional;  // each "[--flag VALUE" and its nested options, the ']' to come
    for (const OptionRow& row : kOptionRows) {
        const Use use = use_in(row, mode.mode);
        if (use == Use::required) required.append(" ").append(flag_and_value(row));
        if (use == Use::optional) optional.push_back(std::string("[").append(flag_and_value(row)));
        if (use == Use::nested) optional.back().append(" [").append(flag_and_value(row)).append("]");
    }
    constexpr std::size_t kWidth = 88, kIndent = 11;
    std::string text = std::string("  ").append(required);
    std::size_t column = text.size();
    for (std::string& group : optional) {
        group.append("]");
        if (column + 1 + group.size() > kWidth) {
            text.append("\n").append(kIndent, ' ');
            column = kIndent;
        } else {
            text.append(" ");
            ++column;
        }
        text.append(group);
        column += group.size();
    }
    return text.append("\n");
}

/// text with indent before each of its lines.
std::string indented(std::string_view text, std::size_t indent) {
    std::string out;
    std::size_t begin = 0;
    while (begin <= text.size()) {
        const auto end = std::min(text.find('\n', begin), text.size());
        out += std::string(indent, ' ') + std::string(text.substr(begin, end - begin)) + "\n";
        begin = end + 1;
    }
    return out;
}

}  // namespace

Options parse_options(std::span<const std::string_view> args) {
    const ScannedArguments scanned = scan_arguments(args);
    Options options;
    options.mode = scanned.mode;
    if (options.mode == Mode::help || options.mode == Mode::version) return options;
    if (!scanned.mode_flag && scanned.given.empty()) throw UsageError("no options given (see host_sim --help)");
    for (const auto& [row, value] : scanned.given) {
        if (use_in(*row, options.mode) == Use::none) {
            throw UsageError("option " + std::string(row->flag) + ": not used by " +
                             std::string(mode_name(options.mode)));
        }
        row->set(options, row->flag, value);
    }
    for (const OptionRow& row : kOptionRows) {
        if (use_in(row, options.mode) != Use::required) continue;
        const bool present = std::any_of(scanned.given.begin(), scanned.given.end(),
                                         [&row](const auto& given) { return given.first == &row; });
        if (!present) throw UsageError(std::string(mode_name(options.mode)) + " needs option " + std::string(row.flag));
    }
    if (options.mode == Mode::run) check_run_combinations(options);
    return options;
}

std::string usage_text() {
    std::string text = "usage:\n";
    for (const ModeRow& mode : kModeRows) {
        if (mode.help.empty()) continue;
        text += synopsis(mode) + indented(mode.help, 6);
    }
    std::string others;
    for (const ModeRow& mode : kModeRows)
        if (mode.help.empty() && mode.flag.starts_with("--"))
            others += (others.empty() ? "" : " | ") + std::string(mode.flag);
    text += "  host_sim " + others + "\n";
    text += "options (each once, as --option VALUE or --option=VALUE; the synopses say\nwhich mode takes which):\n";
    for (const OptionRow& row : kOptionRows) text += "  " + flag_and_value(row) + "\n" + indented(row.help, 6);
    return text +
           "exit status: 0 ok, 2 usage, configuration or output error, 3 verification\n"
           "rejected or numerical failure, 4 verification inconclusive, 1 any other failure\n";
}

}  // namespace pide::host_sim
