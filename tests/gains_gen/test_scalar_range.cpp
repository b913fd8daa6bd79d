// Numeric settings that the controller stores as the header's Scalar are
// checked at that scalar: the saturation limits (pide::OutputStage holds
// them as Scalar) and the output filter's gain T/(tau + T).
#include "pide/gains/config.hpp"
#include "pide/gains/generate.hpp"

#include <doctest/doctest.h>

#include <string>

namespace {

using pide::gains::ConfigError;
using pide::gains::parse_config;

const std::string kPlant = "c = 0\nf = 0\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\n";

std::string error_of(const std::string& extra) {
    try {
        (void)parse_config(kPlant + extra, "plant.conf");
    } catch (const ConfigError& error) {
        return error.what();
    }
    return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("scalar range: saturation limits that overflow float are refused at scalar = float") {
    const std::string message = error_of("saturation = -1e39, 1e39\n");
    CHECK(contains(message,
                   "plant.conf:7: key 'saturation': value '-1e39, 1e39': lo = -1e+39 is out of the range of "
                   "float (magnitudes up to 3.4028235e+38), the header's scalar (the default)"));
    CHECK(contains(message, "pide::Controller stores the limits as its Scalar"));
    CHECK(
        contains(error_of("saturation = 0, 3.5e38\n"), "value '0, 3.5e38': hi = 3.5e+38 is out of the range of float"));
    CHECK(contains(error_of("scalar = float\nsaturation = -3.4028236e38, 1\n"),
                   "plant.conf:8: key 'saturation': value '-3.4028236e38, 1': lo = -3.4028236e+38 is out of the range "
                   "of float (magnitudes up to 3.4028235e+38), the header's scalar (line 7)"));
    // The largest float itself is fine.
    CHECK(error_of("saturation = -3.4028234663852886e38, 3.4028234663852886e38\n").empty());
    CHECK(error_of("scalar = double\nsaturation = -1e39, 1e39\n").empty());
}

TEST_CASE("scalar range: nonzero saturation limits below the smallest normal scalar are refused") {
    // -4e-46 and 4e-46 would be stored as -0 and 0: every input clipped to 0.
    CHECK(contains(error_of("saturation = -4e-46, 4e-46\n"),
                   "plant.conf:7: key 'saturation': value '-4e-46, 4e-46': lo = -4e-46 is below the smallest normal "
                   "float (1.1754944e-38), the header's scalar (the default): it would be stored as 0 or a subnormal"));
    CHECK(contains(error_of("saturation = 0, 1e-40\n"), "hi = 1e-40 is below the smallest normal float"));
    CHECK(contains(error_of("saturation = -1e-38, 1\n"), "lo = -1e-38 is below the smallest normal float"));
    CHECK(error_of("saturation = -1.1754943508222875e-38, 1\n").empty());  // the smallest normal float
    CHECK(error_of("saturation = 0, 1\n").empty());
    CHECK(error_of("saturation = -0, 1\n").empty());
    CHECK(error_of("scalar = double\nsaturation = -4e-46, 4e-46\n").empty());
    CHECK(contains(error_of("scalar = double\nsaturation = -1e-310, 1\n"),
                   "lo = -1e-310 is below the smallest normal double (2.2250738585072014e-308), the header's scalar "
                   "(line 7)"));
}

TEST_CASE("scalar range: an output filter whose gain T/(tau + T) is not a normal scalar is refused") {
    CHECK(contains(error_of("output_filter_tau = 1e40\n"),
                   "plant.conf:7: key 'output_filter_tau': value '1e40': the filter gain T/(tau + T) = 1e-41 is below "
                   "the smallest normal float (1.1754944e-38), the header's scalar (the default): the filtered input "
                   "would never move"));
    CHECK(error_of("output_filter_tau = 1e30\n").empty());
    CHECK(error_of("scalar = double\noutput_filter_tau = 1e40\n").empty());
    CHECK(contains(error_of("scalar = double\noutput_filter_tau = 1e308\n"),
                   "the filter gain T/(tau + T) = 1e-309 is below the smallest normal double"));
    // tau + T overflows double: the gain would be 0 and tau/(tau + T) NaN.
    std::string message;
    try {
        (void)parse_config(
            "c = 0\nf = 0\nD1 = 1e308\nD2 = 1e308\nperiod = 1e308\nsensors = 11\n"
            "scalar = double\noutput_filter_tau = 1e308\n",
            "huge.conf");
    } catch (const ConfigError& error) {
        message = error.what();
    }
    CHECK(contains(message,
                   "huge.conf:8: key 'output_filter_tau': value '1e308': the filter gain T/(tau + T) = 0 is "
                   "below the smallest normal double"));
}

TEST_CASE("scalar range: a header that pide::Controller would reject is not written (1 - c_0 == 0)") {
    // c = 0 and f = -2 give J(0,0) = 2 exactly; with T = D1 the trapezoid weight of lag 0 is 1/2,
    // so c_0 = w_0 T J(0,0) = 1 and the implicit input term U_k (1 - c_0) has no solution.
    const std::string text =
        "c = 0\nf = -2\nD1 = 1\nD2 = 1\nperiod = 1\nsensors = 3\ngrid = 8\n"
        "reconstruction = off\nquadrature = trapezoid\n";
    std::string message;
    try {
        (void)pide::gains::generate(parse_config(text, "plant.conf"));
    } catch (const pide::gains::NumericalError& error) {
        message = error.what();
    }
    CHECK(contains(message,
                   "plant.conf:5: key 'period': value '1': numerical failure: the header would break a rule of "
                   "pide/gains_format.hpp that pide::Controller checks (table j0): 1 - c_0 == 0"));
    std::string nearby = text;
    nearby.replace(nearby.find("f = -2"), 6, "f = -1");  // c_0 = 1/2
    CHECK_NOTHROW((void)pide::gains::generate(parse_config(nearby, "plant.conf")));
}
