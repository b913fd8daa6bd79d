// FNV-1a 64 against its published test vectors; what the canonical form ignores and what it sees.
#include "pide/gains/digest.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace {

using pide::gains::canonical_form;
using pide::gains::config_digest;
using pide::gains::parse_config;

const std::string kBase = "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1\nD2 = 2\nperiod = 0.01\nsensors = 101\n";

std::uint64_t digest_of(const std::string& text) { return config_digest(parse_config(text, "p.conf")); }

}  // namespace

TEST_CASE("digest: FNV-1a 64 test vectors") {
    static_assert(pide::gains::fnv1a64("") == 0xcbf29ce484222325ULL);
    CHECK(pide::gains::fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
    CHECK(pide::gains::fnv1a64("foobar") == 0x85944171f73967e8ULL);
    CHECK(pide::gains::hex_digest(0x85944171f73967e8ULL) == "0x85944171f73967e8");
    CHECK(pide::gains::hex_digest(0x1ULL) == "0x0000000000000001");
}

TEST_CASE("digest: comments, spacing, key order and the file name do not matter") {
    const std::uint64_t reference = digest_of(kBase);
    CHECK(digest_of("# header\n" + kBase + "\n\n# trailer\n") == reference);
    CHECK(digest_of("sensors=101\nperiod = 0.01\nD2 = 2\nD1 = 1\nf = exp( x + y ^ 2 )\nc = sin(pi*x)\n") == reference);
    CHECK(digest_of(kBase + "quadrature = simpson_alt\nscalar = float\n") == reference);  // the defaults
    CHECK(digest_of("c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1.0\nD2 = 2e0\nperiod = 1e-2\nsensors = 101\n") ==
          reference);
    CHECK(config_digest(parse_config(kBase, "other/name.conf")) == reference);
}

TEST_CASE("digest: every key changes it") {
    const std::uint64_t reference = digest_of(kBase);
    for (const char* extra :
         {"grid = 80", "quadrature = trapezoid", "scalar = double", "namespace = other", "output_filter_tau = 0.01",
          "saturation = -1, 1", "reconstruction = off", "allow_discontinuous_kernels = true", "tolerance = 1e-6",
          "max_grid = 640", "sensor_range = -1, 1", "command_limit = 2"}) {
        CAPTURE(extra);
        CHECK(digest_of(kBase + extra + "\n") != reference);
    }
    CHECK(digest_of(kBase + "sensor_range = -1, 1\n") != digest_of(kBase + "sensor_range = -1, 2\n"));
    CHECK(digest_of(kBase + "command_limit = 2\n") != digest_of(kBase + "command_limit = 3\n"));
    CHECK(digest_of(kBase + "sensor_range = -1,1\n") == digest_of(kBase + "sensor_range = -1.0, 1e0\n"));
    CHECK(digest_of("c = sin(pi * x)\nf = exp(x + y^3)\nD1 = 1\nD2 = 2\nperiod = 0.01\nsensors = 101\n") != reference);
    CHECK(digest_of("c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1.5\nD2 = 2\nperiod = 0.01\nsensors = 101\n") !=
          reference);
    CHECK(digest_of("c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1\nD2 = 2\nperiod = 0.01\nsensors = 51\n") != reference);
}

TEST_CASE("digest: history_sums has a line only when it is not the default, auto") {
    using pide::gains::HistorySumsSetting;
    const auto setting = [](const std::string& extra) { return parse_config(kBase + extra, "p.conf").history_sums; };
    CHECK(setting("") == HistorySumsSetting::automatic);
    CHECK(setting("history_sums = auto\n") == HistorySumsSetting::automatic);
    CHECK(setting("history_sums = exponential\n") == HistorySumsSetting::exponential);
    CHECK(setting("history_sums = direct\n") == HistorySumsSetting::direct);
    CHECK(digest_of(kBase + "history_sums = auto\n") == digest_of(kBase));
    const std::string exponential = canonical_form(parse_config(kBase + "history_sums = exponential\n", "p.conf"));
    const std::string direct = canonical_form(parse_config(kBase + "history_sums = direct\n", "p.conf"));
    CHECK(exponential.find("\nhistory_sums=exponential\n") != std::string::npos);
    CHECK(direct.find("\nhistory_sums=direct\n") != std::string::npos);
    CHECK(canonical_form(parse_config(kBase, "p.conf")).find("history_sums") == std::string::npos);
    CHECK(digest_of(kBase + "history_sums = exponential\n") != digest_of(kBase + "history_sums = direct\n"));
    // history_tolerance needs the fits: refused with direct, taken with auto and exponential.
    CHECK_THROWS_WITH_AS(parse_config(kBase + "history_sums = direct\nhistory_tolerance = 1e-8\n", "p.conf"),
                         doctest::Contains("history_tolerance"), std::exception);
    CHECK(parse_config(kBase + "history_tolerance = 1e-8\n", "p.conf").history_tolerance == 1e-8);
    CHECK_THROWS_WITH_AS(parse_config(kBase + "history_sums = some\n", "p.conf"), doctest::Contains("history_sums"),
                         std::exception);
}

namespace {

/// A scratch name no other test process uses at the same time: name + random token + counter.
std::string unique_name(const std::string& name) {
    static const unsigned long long token =
        (static_cast<unsigned long long>(std::random_device{}()) << 32) ^ std::random_device{}();
    static std::atomic<unsigned> counter{0};
    return name + "_" + std::to_string(token) + "_" + std::to_string(counter++);
}

}  // namespace

TEST_CASE("digest: a table's contents count, not its path") {
    const std::filesystem::path directory =
        std::filesystem::temp_directory_path() / unique_name("pide_gains_digest_test");
    std::filesystem::create_directories(directory);
    const auto write = [&](const std::string& name, const std::string& contents) {
        std::ofstream(directory / name) << contents;
    };
    const std::string table = "0,0\n0.25,0.1875\n0.5,0.25\n0.75,0.1875\n1,0\n";
    write("a.csv", table);
    write("b.csv", table);
    write("c.csv", "0,0\n0.25,0.1875\n0.5,0.26\n0.75,0.1875\n1,0\n");
    const std::string rest = "f = 1\nD1 = 1\nD2 = 1\nperiod = 0.1\nsensors = 5\n";
    const auto digest = [&](const char* name) {
        return config_digest(
            parse_config(std::string("c_table = ") + name + "\n" + rest, (directory / "p.conf").string()));
    };
    CHECK(digest("a.csv") == digest("b.csv"));
    CHECK(digest("a.csv") != digest("c.csv"));
    CHECK(canonical_form(parse_config("c_table = a.csv\n" + rest, (directory / "p.conf").string()))
              .find("c_table=" + pide::gains::hex_digest(pide::gains::fnv1a64(table))) != std::string::npos);
    std::filesystem::remove_all(directory);
}
