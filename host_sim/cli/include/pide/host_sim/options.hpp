// pide/host_sim/options.hpp - the host_sim command line, parsed and checked.
//
// One table (options.cpp) lists each valued option once: its flag, the name of its
// value, the function that checks and stores the value, how each mode uses it
// (required, optional, optional within another's brackets, or not at all) and its
// help text. The parser, the "not used by" and "needs option" errors and the
// synopses and option list of usage_text() all read that table, so an option is
// added in one place (and in docs/reference.md, whose synopses a test compares
// with --help). Modes: a single run, --paper, --verify, --sweep, --repair, --help,
// --version (usage_text() gives the synopses).
//
// Every option takes its value as the next argument or after '='
// ("--t-end 12" or "--t-end=12"). Any problem is a UsageError whose message
// names the option and the offending value (for an expression, also the column),
// cut to kEchoLength characters.
// Ranges: --t-end in (0, kMaxTEnd], --d1-true in (0, 1e4], --d2-true in
// [1/kMaxPlantGrid, 1e4], --plant-grid in [2, kMaxPlantGrid].
// Initial data of a single run (pide::gains::Expression, default the paper's):
//   u(x, 0) = u0(x),   U(tau) = v0(1 + tau/D1),   u(1, tau) = p0(1 + tau/D2),
// v0 and p0 in the variable s, D1 and D2 the true plant delays.
// --faults (fault_spec.hpp) needs --scenario compensated: the firmware controller
// is the law that sees (and reports) the faults. So does --noise SIGMA (0 <= SIGMA
// <= pide::sim::kMaxNoiseSigma, outlet_noise.hpp); --seed in a single run seeds
// the noise and needs --noise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pide/host_sim/fault_spec.hpp"
#include "pide/host_sim/option_values.hpp"
#include "pide/gains/expression.hpp"
#include "pide/sim/run_types.hpp"

namespace pide::host_sim {

enum class Mode { run, paper, verify, sweep, repair, help, version };

/// Largest --t-end [s].
inline constexpr double kMaxTEnd = 1e5;
/// --pil: default and largest --cpu-hz [Hz], default and largest --pil-timeout [s].
inline constexpr double kDefaultCpuHz = 168e6;
inline constexpr double kMaxCpuHz = 1e12;
inline constexpr double kDefaultPilTimeout = 10.0;
inline constexpr double kMaxPilTimeout = 3600.0;

struct InitialExpression {
    std::string text;  ///< as given (for messages)
    pide::gains::Expression expression;
};

struct Options {
    Mode mode = Mode::run;
    std::filesystem::path config;
    std::filesystem::path out;
    std::optional<std::filesystem::path> configs_dir;  ///< --paper only
    pide::sim::Scenario scenario = pide::sim::Scenario::compensated;
    std::optional<double> t_end_s;
    std::optional<double> d1_true_s;
    std::optional<double> d2_true_s;
    std::optional<std::size_t> plant_grid;
    std::optional<std::uint64_t> seed;                    ///< --verify, --sweep: random initial data; a run: the noise
    std::optional<InitialExpression> u0, v0, p0;          ///< single run: initial data
    std::optional<FaultSpec> faults;                      ///< single run: sensor faults
    std::optional<double> noise_sigma;                    ///< single run: outlet noise (--noise)
    std::optional<std::string> pil_command;               ///< single run: the controller on the target (--pil)
    std::optional<double> cpu_hz;                         ///< --pil: the target's clock for the deadline check
    std::optional<double> pil_timeout_s;                  ///< --pil: longest wait for one reply
    std::optional<std::filesystem::path> pil_images_dir;  ///< --paper: the PIL images (target_section.hpp)
    std::vector<double> d1_offsets_s;                     ///< --sweep; empty: the sweep's default
    std::vector<double> d2_offsets_s;
    std::vector<double> periods_s;
};

/// args excludes the program name.
Options parse_options(std::span<const std::string_view> args);

std::string usage_text();

}  // namespace pide::host_sim
