// The configuration file: every key, every default, every error message.
#include "pide/gains/config.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "pide/layout.hpp"

namespace {

using pide::gains::Config;
using pide::gains::ConfigError;
using pide::gains::parse_config;

const std::string kMinimal =
    "c = sin(pi * x)\n"
    "f = exp(x + y^2)\n"
    "D1 = 1\n"
    "D2 = 2\n"
    "period = 0.01\n"
    "sensors = 101\n";

/// kMinimal with the line of `key` replaced by `line` (removed when line is empty).
std::string with_line(const std::string& key, const std::string& line) {
    std::string text;
    std::size_t start = 0;
    while (start < kMinimal.size()) {
        const std::size_t end = kMinimal.find('\n', start);
        const std::string current = kMinimal.substr(start, end - start);
        text += current.rfind(key + " =", 0) == 0 ? (line.empty() ? "" : line + "\n") : current + "\n";
        start = end + 1;
    }
    return text;
}

std::string error_of(const std::string& text) {
    try {
        (void)parse_config(text, "plant.conf");
    } catch (const ConfigError& error) {
        return error.what();
    }
    FAIL("no ConfigError for:\n" << text);
    return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("config: the minimal file and its defaults") {
    const Config config = parse_config("# the paper's case\n\n" + kMinimal, "plant.conf");
    CHECK(config.source_path == "plant.conf");
    CHECK(config.input_delay_s == 1.0);
    CHECK(config.state_delay_s == 2.0);
    CHECK(config.period_s == 0.01);
    CHECK(config.sensor_count == 101);
    CHECK_FALSE(config.grid.has_value());
    CHECK(config.quadrature == pide::Quadrature::simpson_alt);
    CHECK_FALSE(config.scalar_is_double);
    CHECK(config.name_space == "pide_gains");
    CHECK(config.output_filter_tau_s == 0.0);
    CHECK_FALSE(config.saturation.has_value());
    CHECK(config.reconstruction == pide::gains::Reconstruction::automatic);
    CHECK_FALSE(config.allow_discontinuous_kernels);
    CHECK(config.relative_tolerance == 1e-5);
    CHECK(config.max_grid == 1280);
    CHECK(config.max_table_bytes == 262144);
    CHECK(config.c_text == "sin(pi * x)");
    CHECK(config.f_text == "exp(x + y^2)");
    CHECK(config.c(0.25) == std::sin(std::numbers::pi * 0.25));
    CHECK(config.f(0.25, 0.5) == std::exp(0.25 + 0.25));
    const auto plant = config.plant();
    CHECK(plant.input_delay_s == 1.0);
    CHECK(plant.state_delay_s == 2.0);
    CHECK(plant.f(0.1, 0.2) == std::exp(0.1 + 0.04));
    CHECK(config.reconstruction_factor() == 1);  // T = dy
}

TEST_CASE("config: every optional key") {
    const Config config = parse_config(kMinimal +
                                           "grid = 80\n"
                                           "quadrature = trapezoid\n"
                                           "scalar = double\n"
                                           "namespace = plant::case_one\n"
                                           "output_filter_tau = 0.02\n"
                                           "saturation = -5, 2.5\n"
                                           "reconstruction = off   # point sensors\n"
                                           "allow_discontinuous_kernels = true\n"
                                           "tolerance = 1e-6\n"
                                           "max_grid = 640\n"
                                           "max_table_bytes = 65536\n",
                                       "plant.conf");
    CHECK(config.grid == std::optional<std::size_t>(80));
    CHECK(config.quadrature == pide::Quadrature::trapezoid);
    CHECK(config.scalar_is_double);
    CHECK(config.name_space == "plant::case_one");
    CHECK(config.output_filter_tau_s == 0.02);
    REQUIRE(config.saturation.has_value());
    CHECK(config.saturation->first == -5.0);
    CHECK(config.saturation->second == 2.5);
    CHECK(config.reconstruction == pide::gains::Reconstruction::off);
    CHECK(config.allow_discontinuous_kernels);
    CHECK(config.relative_tolerance == 1e-6);
    CHECK(config.max_grid == 640);
    CHECK(config.max_table_bytes == 65536);
    CHECK(parse_config(with_line("quadrature", "") + "quadrature = simpson\n", "p").quadrature ==
          pide::Quadrature::simpson);
}

TEST_CASE("config: the reconstruction factor follows pide::layout") {
    const Config fast = parse_config(with_line("period", "period = 0.001"), "plant.conf");
    CHECK(fast.reconstruction_factor() == pide::layout::reconstruction_factor(101, 0.001, true));
    CHECK(fast.reconstruction_factor() == 10);
    const Config off = parse_config(with_line("period", "period = 0.001") + "reconstruction = off\n", "plant.conf");
    CHECK(off.reconstruction_factor() == 1);
}

TEST_CASE("config: source_correction is on by default and acts only with the reconstruction") {
    const Config fast = parse_config(with_line("period", "period = 0.001"), "plant.conf");
    CHECK(fast.source_correction);
    CHECK(fast.source_correction_active());
    const Config fast_off = parse_config(with_line("period", "period = 0.001") + "source_correction = off\n", "p.conf");
    CHECK_FALSE(fast_off.source_correction);
    CHECK_FALSE(fast_off.source_correction_active());
    const Config points = parse_config(with_line("period", "period = 0.001") + "reconstruction = off\n", "p.conf");
    CHECK(points.source_correction);
    CHECK_FALSE(points.source_correction_active());
    CHECK_FALSE(parse_config(kMinimal, "plant.conf").source_correction_active());  // T = dy: R = 1
    CHECK(error_of(kMinimal + "source_correction = yes\n") ==
          "plant.conf:7: key 'source_correction': value 'yes': must be one of: on, off");
}

TEST_CASE("config: error messages name file, line, key and value") {
    const std::string message = error_of(with_line("D1", "D1 = 1.5x"));
    CHECK(message == "plant.conf:3: key 'D1': value '1.5x': malformed number");
}

TEST_CASE("config: checks after parsing report the key's line and value (key_error)") {
    const Config config = parse_config(kMinimal, "plant.conf");
    CHECK(std::string(pide::gains::key_error(config, "period", "too short").what()) ==
          "plant.conf:5: key 'period': value '0.01': too short");
    CHECK(std::string(pide::gains::key_error(config, "max_table_bytes", "too small").what()) ==
          "plant.conf: key 'max_table_bytes': too small");
    REQUIRE(config.key_sites.count("sensors") == 1);
    CHECK(config.key_sites.find("sensors")->second.line == 6);
    CHECK(config.key_sites.find("sensors")->second.value == "101");
}

TEST_CASE("config: max_table_bytes is a whole number of bytes from 1 to 2^40") {
    CHECK(parse_config(kMinimal + "max_table_bytes = 1\n", "p").max_table_bytes == 1);
    CHECK(parse_config(kMinimal + "max_table_bytes = 1099511627776\n", "p").max_table_bytes == 1099511627776U);
    CHECK(error_of(kMinimal + "max_table_bytes = 0\n") ==
          "plant.conf:7: key 'max_table_bytes': value '0': must be >= 1");
    CHECK(error_of(kMinimal + "max_table_bytes = -4096\n") ==
          "plant.conf:7: key 'max_table_bytes': value '-4096': malformed integer (a whole number is expected)");
    CHECK(contains(error_of(kMinimal + "max_table_bytes = 256k\n"),
                   "key 'max_table_bytes': value '256k': malformed integer"));
    CHECK(contains(error_of(kMinimal + "max_table_bytes = 2.5e5\n"), "value '2.5e5': malformed integer"));
    CHECK(contains(error_of(kMinimal + "max_table_bytes =\n"), "key 'max_table_bytes': value '': malformed integer"));
    CHECK(error_of(kMinimal + "max_table_bytes = 1099511627777\n") ==
          "plant.conf:7: key 'max_table_bytes': value '1099511627777': must be <= 1099511627776 (1 TiB)");
    CHECK(contains(error_of(kMinimal + "max_table_bytes = 99999999999999999999999\n"),
                   "out of range: must be <= 1099511627776 (1 TiB)"));
}

TEST_CASE("config: missing keys") {
    for (const char* key : {"c", "f", "D1", "D2", "period", "sensors"}) {
        CAPTURE(key);
        const std::string message = error_of(with_line(key, ""));
        CHECK(message == std::string("plant.conf: key '") + key + "': missing (this key is required)");
    }
}

TEST_CASE("config: unknown and duplicate keys, lines without '='") {
    CHECK(contains(error_of(kMinimal + "delay = 3\n"), "plant.conf:7: key 'delay': value '3': unknown key"));
    CHECK(contains(error_of(kMinimal + "sensros = 3\n"),
                   "plant.conf:7: key 'sensros': value '3': unknown key (did you mean 'sensors'?) (known keys: "));
    CHECK(contains(error_of(kMinimal + "D2 = 3\n"),
                   "plant.conf:7: key 'D2': value '3': duplicate key (first set on line 4)"));
    CHECK(error_of(kMinimal + "sensors 12\n") == "plant.conf:7: expected 'key = value', found 'sensors 12'");
    CHECK(contains(error_of(kMinimal + "c_table = t.csv\n"), "key 'c_table': value 't.csv': conflicts with key 'c'"));
    CHECK(contains(error_of(kMinimal + "f_table = t.csv\n"), "key 'f_table': value 't.csv': conflicts with key 'f'"));
}

TEST_CASE("config: malformed numbers") {
    CHECK(contains(error_of(with_line("D2", "D2 = two")), "plant.conf:4: key 'D2': value 'two': malformed number"));
    CHECK(contains(error_of(with_line("period", "period = 1e-3.5")), "key 'period': value '1e-3.5': malformed number"));
    CHECK(contains(error_of(with_line("period", "period =")), "key 'period': value '': malformed number"));
    CHECK(contains(error_of(with_line("D1", "D1 = inf")), "key 'D1': value 'inf': malformed number"));
    CHECK(contains(error_of(with_line("sensors", "sensors = 10.5")), "key 'sensors': value '10.5': malformed integer"));
    CHECK(contains(error_of(with_line("sensors", "sensors = -4")), "key 'sensors': value '-4': malformed integer"));
    CHECK(contains(error_of(kMinimal + "grid = 1e2\n"), "key 'grid': value '1e2': malformed integer"));
    CHECK(contains(error_of(kMinimal + "output_filter_tau = fast\n"), "value 'fast': malformed number"));
    CHECK(
        contains(error_of(kMinimal + "saturation = -1; 1\n"), "key 'saturation': value '-1; 1': expected two numbers"));
    CHECK(contains(error_of(kMinimal + "saturation = -1, big\n"), "value '-1, big': malformed number"));
    CHECK(contains(error_of(kMinimal + "tolerance = small\n"), "key 'tolerance': value 'small': malformed number"));
    CHECK(parse_config(with_line("D1", "D1 = +1.5e0"), "p").input_delay_s == 1.5);
}

TEST_CASE("config: values out of range") {
    CHECK(contains(error_of(with_line("D1", "D1 = 0")), "plant.conf:3: key 'D1': value '0': must be > 0"));
    CHECK(contains(error_of(with_line("D1", "D1 = -1")), "key 'D1': value '-1': must be > 0"));
    CHECK(contains(error_of(with_line("D2", "D2 = 0")), "plant.conf:4: key 'D2': value '0': must be > 0"));
    CHECK(contains(error_of(with_line("D2", "D2 = -0.5")), "key 'D2': value '-0.5': must be > 0"));
    CHECK(contains(error_of(with_line("period", "period = 0")), "plant.conf:5: key 'period': value '0': must be > 0"));
    CHECK(contains(error_of(with_line("period", "period = -0.01")), "key 'period': value '-0.01': must be > 0"));
    CHECK(contains(error_of(with_line("sensors", "sensors = 2")),
                   "plant.conf:6: key 'sensors': value '2': must be >= 3"));
    CHECK(parse_config(with_line("sensors", "sensors = 3"), "p").sensor_count == 3);
    CHECK(contains(error_of(kMinimal + "grid = 3\n"), "key 'grid': value '3': must be >= 4"));
    CHECK(contains(error_of(kMinimal + "max_grid = 2\n"), "key 'max_grid': value '2': must be >= 8"));
    CHECK(contains(error_of(kMinimal + "output_filter_tau = -0.1\n"), "value '-0.1': must be >= 0"));
    CHECK(contains(error_of(kMinimal + "saturation = 1, 1\n"), "value '1, 1': needs lo < hi"));
    CHECK(contains(error_of(kMinimal + "tolerance = 0\n"), "key 'tolerance': value '0': must be > 0 and < 1"));
}

TEST_CASE("config: grid and max_grid are bounded by the solver's memory, max_grid below by the automatic grid") {
    CHECK(contains(error_of(kMinimal + "grid = 100000\n"),
                   "key 'grid': value '100000': must be <= 10240: the solver needs"));
    CHECK(contains(error_of(kMinimal + "grid = 18446744073709551615\n"),
                   "key 'grid': value '18446744073709551615': must be <= 10240"));
    CHECK(contains(error_of(kMinimal + "grid = 18446744073709551616\n"),
                   "key 'grid': value '18446744073709551616': out of range: must be <= 10240"));
    CHECK(contains(error_of(kMinimal + "max_grid = 20481\n"), "key 'max_grid': value '20481': must be <= 10240"));
    CHECK(parse_config(kMinimal + "grid = 10240\n", "p").grid == std::optional<std::size_t>(pide::gains::kLargestGrid));
    CHECK(parse_config(kMinimal + "max_grid = 10240\n", "p").max_grid == 10240);
    // The automatic grid compares N/4, N/2 and N: a cap below 8 used to become 8 silently.
    CHECK(contains(error_of(kMinimal + "max_grid = 7\n"), "key 'max_grid': value '7': must be >= 8"));
    CHECK(contains(error_of(kMinimal + "max_grid = 4\n"), "key 'max_grid': value '4': must be >= 8"));
    CHECK(parse_config(kMinimal + "max_grid = 8\n", "p").max_grid == 8);
}

TEST_CASE("config: a delay within 1e-9 periods of 0 leaves the controller's history without a lag") {
    // pide::layout::delay_grid(D, T) then has one node (lag 0): pide::Controller
    // rejects such an input history, and the outlet integral would vanish.
    CHECK(contains(error_of(with_line("D1", "D1 = 1e-12")),
                   "plant.conf:3: key 'D1': value '1e-12': D1 = 1e-10 periods is within pide::layout's whole-number "
                   "tolerance (1e-9) of 0: the controller's input history would have no lag but 0; use a longer D1 "
                   "or a shorter period"));
    CHECK(contains(error_of(with_line("D2", "D2 = 5e-12")),
                   "plant.conf:4: key 'D2': value '5e-12': D2 = 5e-10 periods is within pide::layout's whole-number "
                   "tolerance (1e-9) of 0: the controller's outlet history would have no lag but 0"));
    // Just above the tolerance the history has the end node D: accepted.
    const Config config = parse_config(with_line("D1", "D1 = 2e-11"), "p");
    CHECK(pide::layout::delay_grid(config.input_delay_s, config.period_s).node_count == 2);
}

TEST_CASE("config: choices") {
    CHECK(contains(error_of(kMinimal + "quadrature = gauss\n"),
                   "key 'quadrature': value 'gauss': must be one of: simpson_alt, simpson, trapezoid"));
    CHECK(
        contains(error_of(kMinimal + "scalar = half\n"), "key 'scalar': value 'half': must be one of: float, double"));
    CHECK(contains(error_of(kMinimal + "reconstruction = on\n"),
                   "key 'reconstruction': value 'on': must be one of: auto, off"));
    CHECK(contains(error_of(kMinimal + "allow_discontinuous_kernels = yes\n"),
                   "value 'yes': must be one of: true, false"));
}

TEST_CASE("config: namespace names") {
    CHECK(
        contains(error_of(kMinimal + "namespace = 9lives\n"), "key 'namespace': value '9lives': not a C++ namespace"));
    CHECK(contains(error_of(kMinimal + "namespace = a::\n"), "value 'a::': not a C++ namespace"));
    CHECK(contains(error_of(kMinimal + "namespace = my-gains\n"), "not a C++ namespace"));
    CHECK(contains(error_of(kMinimal + "namespace = class\n"), "'class' is a C++ keyword"));
    CHECK(contains(error_of(kMinimal + "namespace = _Gains\n"), "reserved identifier"));
    CHECK(contains(error_of(kMinimal + "namespace = std\n"), "belongs to the library"));
    // Not only as the first component: inside x::std the header's std::uint32_t breaks.
    CHECK(contains(error_of(kMinimal + "namespace = x::std\n"),
                   "key 'namespace': value 'x::std': namespace 'std' belongs to the library"));
    CHECK(contains(error_of(kMinimal + "namespace = a::std::b\n"), "value 'a::std::b': namespace 'std' belongs"));
    CHECK(parse_config(kMinimal + "namespace = a::stdx::pides\n", "p").name_space == "a::stdx::pides");
    CHECK(contains(error_of(kMinimal + "namespace = pide\n"), "belongs to the library"));
    CHECK(parse_config(kMinimal + "namespace = board::pide\n", "p").name_space == "board::pide");
}

TEST_CASE("config: expression errors carry the column inside the value") {
    CHECK(error_of(with_line("c", "c = sin(pi * x")) ==
          "plant.conf:1: key 'c': value 'sin(pi * x': column 11: expected ')' to close the argument list of 'sin', "
          "found end of expression");
    CHECK(
        contains(error_of(with_line("f", "f = exp(x +* y)")), "plant.conf:2: key 'f': value 'exp(x +* y)': column 8:"));
    CHECK(
        contains(error_of(with_line("f", "f = erf(x)")), "key 'f': value 'erf(x)': column 1: unknown function 'erf'"));
    CHECK(contains(error_of(with_line("c", "c = sin(pi * y)")),
                   "key 'c': value 'sin(pi * y)': column 10: unknown variable 'y'"));
    CHECK(contains(error_of(with_line("f", "f = x * t")), "key 'f': value 'x * t': column 5: unknown variable 't'"));
}

TEST_CASE("config: c and f must be finite on their domain") {
    CHECK(contains(error_of(with_line("c", "c = sin(pi * x) / (x - 0.5)")),
                   "key 'c': value 'sin(pi * x) / (x - 0.5)': c is not finite at x = 0.5"));
    CHECK(contains(error_of(with_line("c", "c = sqrt(x - 0.25) * sin(pi * x)")), "c is not finite at x = 0 "));
    CHECK(contains(error_of(with_line("f", "f = 1 / (y - x)")),
                   "key 'f': value '1 / (y - x)': f is not finite at x = 0, y = 0"));
    CHECK(contains(error_of(with_line("f", "f = log(y - 0.5)")), "f is not finite at x = 0, y = 0 "));
    // only 0 <= x <= y <= 1 is the domain of f: a singularity below the diagonal is accepted
    CHECK(parse_config(with_line("f", "f = 1 / (1 + y - x)"), "p").f(0.5, 0.5) == 1.0);
}

TEST_CASE("config: c(0) = c(1) = 0 unless discontinuous kernels are allowed") {
    CHECK(contains(
        error_of(with_line("c", "c = cos(pi * x / 2)")),
        "key 'c': value 'cos(pi * x / 2)': c(0) = 1, but the kernels are continuous only when c(0) = c(1) = 0"));
    CHECK(contains(error_of(with_line("c", "c = x")), "c(1) = 1, but"));
    CHECK(contains(error_of(with_line("c", "c = x")), "allow_discontinuous_kernels = true"));
    const Config allowed = parse_config(with_line("c", "c = x") + "allow_discontinuous_kernels = true\n", "p");
    CHECK(allowed.c(1.0) == 1.0);
    CHECK_NOTHROW((void)parse_config(with_line("c", "c = 0"), "p"));
}

TEST_CASE("config: files") {
    const std::string data = PIDE_GAINS_TEST_DATA_DIR;
    const Config from_file = pide::gains::load_config(data + "/small_float.conf");
    CHECK(from_file.source_path == data + "/small_float.conf");
    CHECK(from_file.name_space == "test_gains_float");
    CHECK(from_file.state_delay_s == 0.73);
    std::string message;
    try {
        (void)pide::gains::load_config(data + "/no_such.conf");
    } catch (const ConfigError& error) {
        message = error.what();
    }
    CHECK(contains(message, data + "/no_such.conf: cannot read '" + data + "/no_such.conf': No such file"));
    message.clear();
    try {
        (void)pide::gains::load_config(data);
    } catch (const ConfigError& error) {
        message = error.what();
    }
    CHECK(message == data + ": cannot read '" + data + "': it is a directory, not a file");
}

TEST_CASE("config: a leading UTF-8 byte order mark is skipped") {
    const Config config = parse_config("\xEF\xBB\xBF" + kMinimal, "p");
    CHECK(config.c_text == parse_config(kMinimal, "p").c_text);
    // Only at the start: elsewhere it is part of the key, and the message shows it.
    CHECK(contains(error_of(kMinimal + "\xEF\xBB\xBFgrid = 40\n"),
                   "unknown key: it contains a UTF-8 byte order mark (EF BB BF), which is skipped only at the start"));
}

TEST_CASE("config: numbers out of the range of double say so") {
    CHECK(
        contains(error_of(with_line("D1", "D1 = 1e-400")),
                 "key 'D1': value '1e-400': out of range: underflows double (nonzero magnitudes below about 4.9e-324"));
    CHECK(contains(error_of(with_line("period", "period = 1e400")),
                   "key 'period': value '1e400': out of range: overflows double"));
    CHECK(contains(error_of(kMinimal + "tolerance = -1e999\n"), "value '-1e999': out of range: overflows double"));
}

TEST_CASE("config: the saturation range contains U = 0, where the loop rests") {
    CHECK(contains(error_of(kMinimal + "saturation = 1, 2\n"),
                   "key 'saturation': value '1, 2': the range must contain 0 (lo <= 0 <= hi): the loop rests at U = 0, "
                   "which this range would clip to 1"));
    CHECK(contains(error_of(kMinimal + "saturation = -2, -0.5\n"), "would clip to -0.5"));
    CHECK(parse_config(kMinimal + "saturation = 0, 2\n", "p").saturation == std::pair<double, double>(0.0, 2.0));
    CHECK(parse_config(kMinimal + "saturation = -3, 0\n", "p").saturation == std::pair<double, double>(-3.0, 0.0));
}

TEST_CASE("config: sensor_range and command_limit are optional and read as numbers") {
    const Config plain = parse_config(kMinimal, "p");
    CHECK_FALSE(plain.sensor_range.has_value());
    CHECK_FALSE(plain.command_limit.has_value());
    const Config config = parse_config(kMinimal + "sensor_range = -2.5, +4e0\ncommand_limit = 0.75\n", "p");
    CHECK(config.sensor_range == std::pair<double, double>(-2.5, 4.0));
    CHECK(config.command_limit == 0.75);
    CHECK(parse_config(kMinimal + "sensor_range = 0, 1\n", "p").sensor_range == std::pair<double, double>(0.0, 1.0));
    CHECK(parse_config(kMinimal + "sensor_range = -1, 0\n", "p").sensor_range == std::pair<double, double>(-1.0, 0.0));
    // With saturation: both are kept (the flag then uses [-B, B], the clamp [lo, hi]).
    const Config both = parse_config(kMinimal + "saturation = -1, 1\ncommand_limit = 3\n", "p");
    CHECK(both.saturation == std::pair<double, double>(-1.0, 1.0));
    CHECK(both.command_limit == 3.0);
    // Outlet feedback takes them too (the range applies to the outlet sample).
    const Config outlet = parse_config(
        "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1\nD2 = 2\nperiod = 0.01\nfeedback = outlet\nsensor_range = -5, 5\n"
        "command_limit = 10\n",
        "p");
    CHECK(outlet.sensor_range == std::pair<double, double>(-5.0, 5.0));
    CHECK(outlet.command_limit == 10.0);
}

TEST_CASE("config: sensor_range errors name the file, line, key and value") {
    CHECK(contains(error_of(kMinimal + "sensor_range = 3\n"),
                   "plant.conf:7: key 'sensor_range': value '3': expected two numbers 'lo, hi'"));
    CHECK(contains(error_of(kMinimal + "sensor_range = -1, big\n"),
                   "plant.conf:7: key 'sensor_range': value '-1, big': malformed number (expected two finite numbers "
                   "'lo, hi')"));
    CHECK(contains(error_of(kMinimal + "sensor_range = -inf, 1\n"), "value '-inf, 1': malformed number"));
    CHECK(contains(error_of(kMinimal + "sensor_range = nan, 1\n"), "value 'nan, 1': malformed number"));
    CHECK(contains(error_of(kMinimal + "sensor_range = -1, 1e999\n"),
                   "value '-1, 1e999': out of range: overflows double"));
    CHECK(contains(error_of(kMinimal + "sensor_range = 2, -2\n"), "key 'sensor_range': value '2, -2': needs lo < hi"));
    CHECK(contains(error_of(kMinimal + "sensor_range = 1, 1\n"), "value '1, 1': needs lo < hi"));
    CHECK(contains(error_of(kMinimal + "sensor_range = 0.5, 2\n"),
                   "key 'sensor_range': value '0.5, 2': the range must contain 0 (lo <= 0 <= hi): the samples of the "
                   "plant at rest are 0"));
    CHECK(contains(error_of(kMinimal + "sensor_range = -2, -0.5\n"), "the range must contain 0"));
    CHECK(
        contains(error_of(kMinimal + "sensor_range = -1e39, 1\n"),
                 "key 'sensor_range': value '-1e39, 1': lo = -1e+39 is out of the range of float (magnitudes up to "
                 "3.4028235e+38), the header's scalar (the default): pide::Controller stores the range as its Scalar"));
    CHECK(contains(error_of(kMinimal + "sensor_range = -1, 1e-40\n"), "hi = 1e-40 is below the smallest normal float"));
    CHECK(parse_config(kMinimal + "scalar = double\nsensor_range = -1e39, 1e39\n", "p").sensor_range.has_value());
    CHECK(contains(error_of(kMinimal + "sensor_range = -1, 1\nsensor_range = -2, 2\n"),
                   "plant.conf:8: key 'sensor_range': value '-2, 2': duplicate key (first set on line 7)"));
}

TEST_CASE("config: command_limit errors name the file, line, key and value") {
    CHECK(contains(error_of(kMinimal + "command_limit = 0\n"),
                   "plant.conf:7: key 'command_limit': value '0': must be > 0 (the flag rises when |U_cmd| > "
                   "command_limit)"));
    CHECK(contains(error_of(kMinimal + "command_limit = -2\n"), "key 'command_limit': value '-2': must be > 0"));
    CHECK(contains(error_of(kMinimal + "command_limit = large\n"),
                   "key 'command_limit': value 'large': malformed number"));
    CHECK(contains(error_of(kMinimal + "command_limit = inf\n"), "key 'command_limit': value 'inf': malformed number"));
    CHECK(
        contains(error_of(kMinimal + "command_limit = 1, 2\n"), "key 'command_limit': value '1, 2': malformed number"));
    CHECK(contains(error_of(kMinimal + "command_limit = 1e39\n"),
                   "key 'command_limit': value '1e39': command_limit = 1e+39 is out of the range of float"));
    CHECK(
        contains(error_of(kMinimal + "command_limit = 1e-40\n"),
                 "command_limit = 1e-40 is below the smallest normal float (1.1754944e-38), the header's scalar (the "
                 "default): it would be stored as 0 or a subnormal (pide::Controller stores the bound as its Scalar)"));
    CHECK(parse_config(kMinimal + "scalar = double\ncommand_limit = 1e39\n", "p").command_limit == 1e39);
}
