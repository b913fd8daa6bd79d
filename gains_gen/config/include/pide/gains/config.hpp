// pide/gains/config.hpp - the plant configuration file: `key = value` lines.
//
//     # comment                       blank lines and '#' comments are ignored
//     c = sin(pi * x)                 (or c_table = FILE)     required, one of the two
//     f = exp(x + y^2)                (or f_table = FILE)     required, one of the two
//     D1 = 1                          input delay [s], > 0    required
//     D2 = 2                          state delay [s], > 0    required
//     period = 0.001                  controller period T [s], > 0   required
//     sensors = 101                   point sensors on [0, 1], ends included, >= 3   required
//     grid = 320                      solver N (default: automatic)
//     quadrature = simpson_alt        simpson_alt | simpson | trapezoid
//     scalar = float                  float | double
//     namespace = pide_gains          C++ namespace of the header (a::b allowed)
//     output_filter_tau = 0           first-order output filter [s], >= 0 (0: none)
//     saturation = -5, 5              input limits lo < hi (default: none)
//     reconstruction = auto           auto | off (transport reconstruction, docs/numerics.md 5)
//     source_correction = on          on | off: source-term correction of the reconstruction
//                                     (pide/source_correction.hpp); only acts when R > 1
//     allow_discontinuous_kernels = false   accept c(0) != 0 or c(1) != 0
//     tolerance = 1e-5                relative table error of the automatic grid
//     max_grid = 1280                 cap of the automatic grid
//
// Table paths are relative to the configuration file's directory. Every
// error is a ConfigError with the message "FILE:LINE: key 'k': value 'v':
// what is wrong" (a missing key has no line: "FILE: key 'k': ...").
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pide/gains_format.hpp"
#include "pide/kernels.hpp"

namespace pide::gains {

enum class Reconstruction { automatic, off };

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
    std::optional<std::pair<double, double>> saturation;  ///< (lo, hi)
    Reconstruction reconstruction = Reconstruction::automatic;
    bool source_correction = true;  ///< as configured; see source_correction_active()
    bool allow_discontinuous_kernels = false;

    std::size_t reconstruction_factor() const;  ///< pide::layout::reconstruction_factor
    bool source_correction_active() const;      ///< source_correction and reconstruction_factor() > 1
    pide::kernels::Plant plant() const;
};

class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Reads and validates a configuration file; throws ConfigError.
Config load_config(const std::filesystem::path& path);

/// Parses configuration text; table paths are resolved against the directory
/// of source_name. Throws ConfigError.
Config parse_config(std::string_view text, std::string_view source_name);

}  // namespace pide::gains
