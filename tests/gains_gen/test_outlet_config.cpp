// feedback = outlet in the configuration: the keys it refuses, filter_tolerance, the
// periods that fit the observer grid, and the canonical form. The nearest usable periods
// are found here by exact integer arithmetic on the delays as fractions, not by the
// library's search.
#include <doctest/doctest.h>

#include <cstdlib>
#include <numeric>
#include <optional>
#include <string_view>
#include <string>

#include "pide/gains/config.hpp"
#include "pide/gains/digest.hpp"
#include "pide/gains/observer_grid.hpp"

namespace {

using pide::gains::Config;
using pide::gains::ConfigError;
using pide::gains::parse_config;

std::string plant(const std::string& d1, const std::string& d2, const std::string& period) {
    return "c = sin(pi * x)\n"
           "f = exp(x + y^2)\n"
           "D1 = " +
           d1 +
           "\n"
           "D2 = " +
           d2 +
           "\n"
           "period = " +
           period + "\n";
}

const std::string kOutlet = plant("1", "2", "0.01") + "feedback = outlet\n";  // feedback on line 6

std::string error_of(const std::string& text) {
    try {
        parse_config(text, "outlet.conf");
    } catch (const ConfigError& error) {
        return error.what();
    }
    return "(no error)";
}

/// The smallest N >= 1 with N * (p/q) whole for both delays given as p/q: lcm of the reduced denominators.
long long grid_step(long long p1, long long q1, long long p2, long long q2) {
    const long long r1 = q1 / std::gcd(p1, q1), r2 = q2 / std::gcd(p2, q2);
    return std::lcm(r1, r2);
}

/// The N' named in "... (1/N') ..." after `after` in message (the which-th such
/// period), and checks that the decimal before it reads back as 1/N'.
std::optional<long long> named_grid(const std::string& message, const std::string& after, std::size_t which) {
    const std::string rest = message.substr(message.find(after));
    std::size_t index = 0;
    for (std::size_t at = rest.find(" (1/"); at != std::string::npos; at = rest.find(" (1/", at + 1), ++index) {
        const std::size_t close = rest.find(')', at);
        std::size_t start = at;
        while (start > 0 && std::string_view("0123456789.e-").find(rest[start - 1]) != std::string_view::npos) --start;
        if (close == std::string::npos || start == at) continue;
        if (index != which) continue;
        const long long grid = std::atoll(rest.substr(at + 4, close - at - 4).c_str());
        CHECK(std::strtod(rest.substr(start, at - start).c_str(), nullptr) == 1.0 / static_cast<double>(grid));
        return grid;
    }
    return std::nullopt;
}

}  // namespace

TEST_CASE("outlet config: the feedback kind, one sensor (the outlet), no reconstruction, the filter tolerance") {
    const Config outlet = parse_config(kOutlet, "outlet.conf");
    CHECK(outlet.feedback == pide::Feedback::outlet);
    CHECK(outlet.sensor_count == 1);
    CHECK(outlet.reconstruction_factor() == 1);
    CHECK_FALSE(outlet.source_correction_active());
    CHECK(outlet.filter_tolerance == pide::solver::FirOptions{}.tail_tolerance);
    CHECK(parse_config(kOutlet + "filter_tolerance = 0\n", "outlet.conf").filter_tolerance == 0.0);
    CHECK(parse_config(kOutlet + "filter_tolerance = 2.5e-7\n", "outlet.conf").filter_tolerance == 2.5e-7);

    const Config state = parse_config(plant("1", "2", "0.01") + "sensors = 101\n", "state.conf");
    CHECK(state.feedback == pide::Feedback::state);
    CHECK(parse_config(plant("1", "2", "0.01") + "sensors = 101\nfeedback = state\n", "s.conf").feedback ==
          pide::Feedback::state);
}

TEST_CASE("outlet config: keys without meaning for the outlet sensor alone are refused, naming key, line and why") {
    CHECK(error_of(kOutlet + "sensors = 101\n") ==
          "outlet.conf:7: key 'sensors': value '101': feedback = outlet (line 6) measures the outlet y = u(1, t) "
          "alone, so the controller has no sensors along the plant: remove 'sensors' or set feedback = state");
    CHECK(error_of(kOutlet + "reconstruction = off\n") ==
          "outlet.conf:7: key 'reconstruction': value 'off': feedback = outlet (line 6) has no sensors along the "
          "plant: the transport reconstruction between them and its source-term correction do not exist; remove "
          "'reconstruction' or set feedback = state");
    CHECK(error_of(kOutlet + "source_correction = on\n")
              .rfind("outlet.conf:7: key 'source_correction': value 'on': feedback = outlet (line 6) has no sensors",
                     0) == 0);
    // The key order in the file does not matter: sensors above feedback.
    CHECK(error_of(plant("1", "2", "0.01") + "sensors = 11\nfeedback = outlet\n")
              .rfind("outlet.conf:6: key 'sensors': value '11': feedback = outlet (line 7)", 0) == 0);
    CHECK(error_of(plant("1", "2", "0.01") + "sensors = 101\nfilter_tolerance = 1e-6\n") ==
          "outlet.conf:7: key 'filter_tolerance': value '1e-6': applies to feedback = outlet only (the cut of its two "
          "filters); remove it or set feedback = outlet");
    CHECK(error_of(kOutlet + "filter_tolerance = 1\n") ==
          "outlet.conf:7: key 'filter_tolerance': value '1': must be >= 0 and < 1");
    CHECK(error_of(kOutlet + "filter_tolerance = -1e-9\n") ==
          "outlet.conf:7: key 'filter_tolerance': value '-1e-9': must be >= 0 and < 1");
    CHECK(error_of(kOutlet + "filter_tolerance = tiny\n") ==
          "outlet.conf:7: key 'filter_tolerance': value 'tiny': malformed number");
    CHECK(error_of(plant("1", "2", "0.01") + "feedback = observer\n") ==
          "outlet.conf:6: key 'feedback': value 'observer': must be one of: state, outlet");
    // State feedback still needs its sensors.
    CHECK(error_of(plant("1", "2", "0.01")) == "outlet.conf: key 'sensors': missing (this key is required)");
}

TEST_CASE("outlet config: a period off the observer grid is refused with the nearest usable periods on both sides") {
    // T = 0.003: 1/T = 333.3; D1 = 1, D2 = 2 are whole at every T = 1/N, so N' = 333 and 334.
    {
        const std::string message = error_of(plant("1", "2", "0.003") + "feedback = outlet\n");
        MESSAGE(message);
        CHECK(message.rfind("outlet.conf:5: key 'period': value '0.003': 1/T = 333.333, D1/T = 333.333 and D2/T = "
                            "666.667 are not whole numbers",
                            0) == 0);
        CHECK(named_grid(message, "nearest usable periods", 0) == 333);
        CHECK(named_grid(message, "nearest usable periods", 1) == 334);
    }
    // D1 = 5/4, D2 = 21/10: N must be a multiple of lcm(4, 10) = 20; 1/T = 90.9 -> 80 and 100.
    {
        const long long step = grid_step(5, 4, 21, 10);
        REQUIRE(step == 20);
        const std::string message = error_of(plant("1.25", "2.1", "0.011") + "feedback = outlet\n");
        MESSAGE(message);
        CHECK(named_grid(message, "nearest usable periods", 0) == (90 / step) * step);
        CHECK(named_grid(message, "nearest usable periods", 1) == (90 / step + 1) * step);
    }
    // 1/T whole, D1/T = 100.5 not: only D1 is named; N' a multiple of 200, none below 100.
    {
        const std::string message = error_of(plant("1.005", "2", "0.01") + "feedback = outlet\n");
        MESSAGE(message);
        CHECK(message.rfind("outlet.conf:5: key 'period': value '0.01': D1/T = 100.5 is not a whole number", 0) == 0);
        CHECK(message.find("': 1/T =") == std::string::npos);
        CHECK(message.find("D2/T =") == std::string::npos);
        CHECK(message.find("the nearest usable period is ") != std::string::npos);
        CHECK(named_grid(message, "the nearest usable period is", 0) == grid_step(201, 200, 2, 1));
    }
    // T = 1 fits the delays but has one cell: the observer needs 1/T >= 2.
    {
        const std::string message = error_of(plant("1", "2", "1") + "feedback = outlet\n");
        MESSAGE(message);
        CHECK(message.find("1/T = 1 is outside 2 .. 4096") != std::string::npos);
        CHECK(named_grid(message, "the nearest usable period is", 0) == 2);
    }
    // Delays with no whole count up to the largest observer grid.
    {
        const std::string message = error_of(plant("1.2345678901", "2", "0.01") + "feedback = outlet\n");
        MESSAGE(message);
        CHECK(message.find("no period 1/N with N in 2 .. 4096 puts D1 and D2 on whole periods") != std::string::npos);
    }
    // Usable periods parse: 1/N for the N the message named, and the paper's 0.001.
    CHECK(parse_config(plant("1", "2", "0.0030030030030030030") + "feedback = outlet\n", "o.conf").period_s ==
          1.0 / 333);
    CHECK(parse_config(plant("1.25", "2.1", "0.0125") + "feedback = outlet\n", "o.conf").feedback ==
          pide::Feedback::outlet);
    CHECK(parse_config(plant("1", "2", "0.001") + "feedback = outlet\n", "o.conf").feedback == pide::Feedback::outlet);
    CHECK(pide::gains::observer_grid(0.001, 1.0, 2.0) == 1000);
    CHECK(pide::gains::observer_grid(0.0125, 1.25, 2.1) == 80);
    CHECK_FALSE(pide::gains::observer_grid(1.0 / 5000, 1.0, 2.0).has_value());  // above the largest grid
}

TEST_CASE("outlet config: the canonical form names the feedback and the tolerance, and not the sensor keys") {
    const std::string outlet = pide::gains::canonical_form(parse_config(kOutlet, "outlet.conf"));
    CHECK(outlet.find("feedback=outlet\n") != std::string::npos);
    CHECK(outlet.find("filter_tolerance=1e-04\n") != std::string::npos);
    CHECK(outlet.find("sensors=") == std::string::npos);
    CHECK(outlet.find("reconstruction=") == std::string::npos);
    CHECK(outlet.find("source_correction=") == std::string::npos);
    const Config tighter = parse_config(kOutlet + "filter_tolerance = 1e-8\n", "outlet.conf");
    CHECK(pide::gains::config_digest(tighter) != pide::gains::config_digest(parse_config(kOutlet, "outlet.conf")));
    // State feedback: no new lines, with or without an explicit feedback = state.
    const std::string state =
        pide::gains::canonical_form(parse_config(plant("1", "2", "0.01") + "sensors = 101\n", "s.conf"));
    CHECK(state.find("feedback") == std::string::npos);
    CHECK(state.find("filter_tolerance") == std::string::npos);
    CHECK(state == pide::gains::canonical_form(
                       parse_config(plant("1", "2", "0.01") + "sensors = 101\nfeedback = state\n", "s.conf")));
}
