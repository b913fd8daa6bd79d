// pide/gains/config.hpp - the plant configuration file: `key = value` lines.
//
//     # comment                       blank lines and '#' comments are ignored
//     c = sin(pi * x)                 one key per line, each at most once
//     period = 0.001
//
// The keys, what their values may be and their defaults are one table,
// pide/gains/config_keys.hpp (src/config_keys.cpp), which parse_config reads
// them by and docs/reference.md documents row by row (a test compares the two).
//
// Table paths are relative to the configuration file's directory; tables
// must be regular files, and tables and the configuration at most 64 MiB
// (pide/gains/table_file.hpp). Every
// error is a ConfigError with the message "FILE:LINE: key 'k': value 'v':
// what is wrong" (a missing key has no line: "FILE: key 'k': ..."); checks
// made after parsing use key_error() for the same form.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pide/gains_format.hpp"
#include "pide/solver.hpp"
#include "pide/quadrature.hpp"

namespace pide::gains {

enum class Reconstruction { automatic, off };
/// hold_midpoint: where every jump of the held input meets a sample (auto), required (on), or never.
enum class HoldMidpoint { automatic, on, off };
/// history_sums: exponential sums per segment where they take fewer instructions than the
/// segment's dot product (auto), wherever a fit passes (exponential), or dot products (direct).
/// The header records the outcome, pide::HistorySums (exponential when a segment is kept).
enum class HistorySumsSetting { automatic, exponential, direct };
constexpr const char* history_sums_setting_name(HistorySumsSetting s) {
    return s == HistorySumsSetting::automatic     ? "auto"
           : s == HistorySumsSetting::exponential ? "exponential"
                                                  : "direct";
}

inline constexpr std::size_t kDefaultMaxTableBytes = 262144;                ///< 256 KiB
inline constexpr std::size_t kLargestMaxTableBytes = std::size_t{1} << 40;  ///< 1 TiB

/// Largest `grid` and `max_grid`. The solver holds about 2 (N+1)^2 doubles at
/// its peak (the J table, the packed K triangle, the sampled f, and the grids
/// N/2 and N/4 of the Richardson estimate), 16 N^2 bytes as measured: 0.1 GB at
/// N = 2560, 0.4 GB at 5120, so about 1.7 GB and some 11 s at this limit.
inline constexpr std::size_t kLargestGrid = 10240;

/// Smallest `max_grid`: the automatic grid starts from the pair N/2, N with
/// N/4 below, and the solver's smallest grid is 4.
inline constexpr std::size_t kSmallestMaxGrid = 8;

struct Config {
    std::string source_path;  ///< the file as named by the caller (for messages)

    std::function<double(double)> c;          ///< c(x), x in [0, 1]
    std::function<double(double, double)> f;  ///< f(x, y), 0 <= x <= y <= 1
    std::string c_text, f_text;               ///< expression as written, or the table path as written
    std::optional<std::uint64_t> c_table_digest, f_table_digest;  ///< FNV-1a 64 of the table bytes
    std::vector<std::filesystem::path> table_files;               ///< resolved table paths

    double input_delay_s = 0.0;  ///< D1
    double state_delay_s = 0.0;  ///< D2
    double period_s = 0.0;       ///< T
    std::size_t sensor_count = 0;

    std::optional<std::size_t> grid;
    double relative_tolerance = 1e-5;
    std::size_t max_grid = 1280;
    pide::Quadrature quadrature = pide::Quadrature::simpson_alt;
    bool scalar_is_double = false;
    std::string name_space = "pide_gains";
    double output_filter_tau_s = 0.0;
    std::optional<std::pair<double, double>> saturation;    ///< (lo, hi)
    std::optional<std::pair<double, double>> sensor_range;  ///< (lo, hi): plausible samples
    std::optional<double> command_limit;                    ///< B: flag |U_cmd| > B
    Reconstruction reconstruction = Reconstruction::automatic;
    bool source_correction = true;                         ///< as configured; see source_correction_active()
    HoldMidpoint hold_midpoint = HoldMidpoint::automatic;  ///< as configured; see hold_midpoint_active()
    bool allow_discontinuous_kernels = false;
    std::size_t max_table_bytes = kDefaultMaxTableBytes;                  ///< budget of the header's tables [bytes]
    pide::Feedback feedback = pide::Feedback::state;                      ///< outlet: sensor_count 1, no reconstruction
    double filter_tolerance = pide::solver::FirOptions{}.tail_tolerance;  ///< outlet FIR cut past the bulk
    HistorySumsSetting history_sums = HistorySumsSetting::automatic;      ///< outlet and input history sums
    std::optional<double> history_tolerance;  ///< auto, exponential: max fit error relative to max |coefficient|
    /// history_tolerance, or the default of the scalar's rounding: 1e-7 (float), 1e-13 (double).
    double history_fit_tolerance() const { return history_tolerance.value_or(scalar_is_double ? 1e-13 : 1e-7); }

    struct KeySite {
        std::size_t line = 0;
        std::string value;  ///< as written
    };
    std::map<std::string, KeySite, std::less<>> key_sites;  ///< where each key of the file was set

    std::size_t reconstruction_factor() const;  ///< pide::layout::reconstruction_factor; 1 for outlet feedback
    bool source_correction_active() const;      ///< source_correction and reconstruction_factor() > 1
    /// State feedback, hold_midpoint not off, and pide::hold_midpoint_fits (D1, D2 and dy whole periods).
    bool hold_midpoint_active() const;
    pide::solver::Plant plant() const;
};

class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// "FILE:LINE: key 'k': value 'v': what" for a key of config's file, or
/// "FILE: key 'k': what" when the file did not set it.
ConfigError key_error(const Config& config, std::string_view key, std::string_view what);

/// The bytes of a configuration file: a regular file, or a pipe or device
/// (--config <(...)), read once and at most kMaxInputFileBytes
/// (pide/gains/table_file.hpp); throws ConfigError("FILE: cannot read ...").
std::string read_config_file(const std::filesystem::path& path);

/// Reads and validates a configuration file; throws ConfigError.
Config load_config(const std::filesystem::path& path);

/// The table files (c_table, f_table) that configuration text names,
/// resolved as parse_config resolves them (split into lines as parse_config
/// splits them, a byte order mark included); found even when the rest of the
/// text has errors, so that a caller can keep its outputs off them.
std::vector<std::filesystem::path> named_table_files(std::string_view text, std::string_view source_name);

/// Parses configuration text; table paths are resolved against the directory
/// of source_name. Throws ConfigError.
Config parse_config(std::string_view text, std::string_view source_name);

}  // namespace pide::gains
