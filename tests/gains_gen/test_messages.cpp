// Messages of gains_gen: the automatic grid's failure names its keys, a
// character that is not ASCII is shown whole, echoed values are cut to about
// 80 characters, and the JSON report is valid UTF-8 whatever the paths hold.
#include <doctest/doctest.h>

#include <string>

#include "cli_run.hpp"
#include "pide/gains/config.hpp"
#include "pide/gains/expression.hpp"
#include "pide/gains/generate.hpp"
#include "pide/gains/report_writer.hpp"
#include "pide/gains/table_file.hpp"

namespace {

using pide_test::contains;

const std::string kPaper = "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\n";

template <class Error, class Action>
std::string error_of(Action&& action) {
    try {
        action();
    } catch (const Error& error) {
        return error.what();
    }
    return {};
}

std::string config_error(const std::string& text) {
    return error_of<pide::gains::ConfigError>([&] { (void)pide::gains::parse_config(text, "plant.conf"); });
}

std::string generate_error(const std::string& text) {
    return error_of<pide::gains::NumericalError>(
        [&] { (void)pide::gains::generate(pide::gains::parse_config(text, "plant.conf")); });
}

/// Whether bytes are well-formed UTF-8 (no overlong forms, surrogates or values above U+10FFFF).
bool valid_utf8(const std::string& bytes) {
    for (std::size_t i = 0; i < bytes.size();) {
        const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(bytes[k]); };
        const unsigned lead = byte(i);
        std::size_t length = lead < 0x80 ? 1 : (lead >> 5) == 6 ? 2 : (lead >> 4) == 14 ? 3 : (lead >> 3) == 30 ? 4 : 0;
        if (length == 0 || i + length > bytes.size()) return false;
        unsigned code = length == 1 ? lead : lead & (0x7Fu >> length);
        for (std::size_t k = 1; k < length; ++k) {
            if ((byte(i + k) & 0xC0) != 0x80) return false;
            code = (code << 6) | (byte(i + k) & 0x3Fu);
        }
        const unsigned smallest[] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        i += length;
    }
    return true;
}

}  // namespace

TEST_CASE("messages: an automatic grid that cannot reach the tolerance names tolerance and max_grid with their lines") {
    const std::string both = generate_error(kPaper + "tolerance = 1e-13\nmax_grid = 80\n");
    CHECK(contains(both,
                   "plant.conf:7: key 'tolerance': value '1e-13': numerical failure: the automatic grid cannot "
                   "reach relative error 1e-13 within max_grid = 80 (estimate "));
    CHECK(contains(both, " at grid 80; max_grid on line 8); raise max_grid or tolerance"));
    const std::string cap_only = generate_error(kPaper + "max_grid = 8\n");
    CHECK(contains(cap_only,
                   "plant.conf:7: key 'max_grid': value '8': numerical failure: the automatic grid cannot "
                   "reach relative error 1e-05 within max_grid = 8 (estimate "));
    CHECK(contains(cap_only, " at grid 8; tolerance not set: the default); raise max_grid or tolerance"));
}

TEST_CASE("messages: a character that is not ASCII is shown whole, with its code point") {
    const std::string minus = config_error(kPaper.substr(0, kPaper.find("f =")) + "f = x \xE2\x88\x92 y\n" +
                                           kPaper.substr(kPaper.find("D1")));
    CHECK(minus ==
          "plant.conf:2: key 'f': value 'x \xE2\x88\x92 y': column 3: unexpected character '\xE2\x88\x92' (U+2212)");
    CHECK(contains(config_error("c = \xC3\xA9\n" + kPaper.substr(kPaper.find("f ="))),
                   "column 1: unexpected character '\xC3\xA9' (U+00E9)"));
    CHECK(contains(config_error("c = x * \xF0\x9F\x98\x80\n" + kPaper.substr(kPaper.find("f ="))),
                   "column 5: unexpected character '\xF0\x9F\x98\x80' (U+1F600)"));
    // Bytes that are not UTF-8 are named as bytes.
    CHECK(contains(config_error("c = x \xFF\n" + kPaper.substr(kPaper.find("f ="))),
                   "column 3: unexpected byte 0xFF (not UTF-8)"));
    CHECK(contains(config_error("c = x \xE2\x88\n" + kPaper.substr(kPaper.find("f ="))),
                   "column 3: unexpected byte 0xE2 (not UTF-8)"));
    try {
        (void)pide::gains::Expression::compile("1 + \xE2\x88\x92x", pide::gains::Variables::x);
        FAIL("no error");
    } catch (const pide::gains::ExpressionError& error) {
        CHECK(error.column() == 5);
        CHECK(error.message() == "unexpected character '\xE2\x88\x92' (U+2212)");
    }
}

/// Length of the known keys as an unknown-key message lists them ("k1, k2, ...").
std::size_t known_keys_length() {
    const std::string message = config_error(kPaper + "no_such_key = 1\n");
    const std::size_t at = message.find("known keys: ");
    return at == std::string::npos ? 0 : message.size() - at;
}

TEST_CASE("messages: echoed values are cut to about 80 characters") {
    const std::string huge(5'000'000, '7');
    const std::string cut = std::string(80, '7') + "...' (5000001 bytes)";
    const std::string number =
        config_error("D1 = " + huge + "x\n" + kPaper.substr(0, kPaper.find("D1")) + kPaper.substr(kPaper.find("D2")));
    CAPTURE(number.substr(0, 400));
    CHECK(number.size() < 400);
    CHECK(contains(number, "key 'D1': value '" + cut + ": malformed number"));
    const std::string expression = config_error("c = " + huge + "q\n" + kPaper.substr(kPaper.find("f =")));
    CHECK(expression.size() < 400);
    CHECK(contains(expression, "value '" + cut + ": column 1: malformed number '" + cut));
    const std::string key = config_error(kPaper + huge + " = 1\n");
    CHECK(key.size() < 200 + known_keys_length());  // the cut key, and the list of the known keys
    CHECK(contains(key, "plant.conf:7: key '" + std::string(80, '7') + "...' (5000000 bytes): value '1': unknown key"));
    const std::string line = config_error(kPaper + huge + "\n");
    CHECK(line.size() < 400);
    CHECK(line == "plant.conf:7: expected 'key = value', found '" + std::string(80, '7') + "...' (5000000 bytes)");
    const std::string table = error_of<pide::gains::TableError>(
        [&] { (void)pide::gains::parse_c_table("0,0\n0.5," + huge + "q\n1,0\n", "c.csv"); });
    CHECK(table.size() < 400);
    CHECK(contains(table, "c.csv:2: column 2: malformed number '" + cut));
    // A cut never splits a character: 79 ASCII bytes and then 'é' (2 bytes) keep the 'é'.
    const std::string accent = config_error("c = " + std::string(79, 'x') + "\xC3\xA9" + std::string(100, 'x') + "\n" +
                                            kPaper.substr(kPaper.find("f =")));
    CHECK(contains(accent, "value '" + std::string(79, 'x') + "\xC3\xA9...' (181 bytes)"));
    // Control characters and bytes that are not UTF-8 are shown as \xNN.
    CHECK(
        contains(config_error("c = x\x01+ \xFF\n" + kPaper.substr(kPaper.find("f ="))),
                 "plant.conf:1: key 'c': value 'x\\x01+ \\xFF': column 2: unexpected byte 0x01 (a control character)"));
    // Short values are echoed whole.
    CHECK(contains(config_error(kPaper + "grid = " + std::string(80, '9') + "\n"),
                   "value '" + std::string(80, '9') + "': "));
}

TEST_CASE("messages: JSON strings are valid UTF-8, and each byte that is not UTF-8 becomes \\u00XX") {
    using pide::gains::json_string;
    CHECK(json_string("plain") == "\"plain\"");
    CHECK(json_string("caf\xC3\xA9 \xE2\x88\x92 \xF0\x9F\x98\x80") == "\"caf\xC3\xA9 \xE2\x88\x92 \xF0\x9F\x98\x80\"");
    CHECK(json_string("a\xFF"
                      "b") == "\"a\\u00ffb\"");
    CHECK(json_string("\xC0\xAF") == "\"\\u00c0\\u00af\"");                        // overlong '/'
    CHECK(json_string("\xED\xA0\x80") == "\"\\u00ed\\u00a0\\u0080\"");             // a surrogate
    CHECK(json_string("\xF4\x90\x80\x80") == "\"\\u00f4\\u0090\\u0080\\u0080\"");  // above U+10FFFF
    CHECK(json_string("x\xE2\x88") == "\"x\\u00e2\\u0088\"");                      // cut short
    CHECK(json_string("\xE2\x88"
                      "a") == "\"\\u00e2\\u0088a\"");
    CHECK(json_string("\x7F") == "\"\x7F\"");
    for (const std::string& bytes :
         {std::string("\xFF\xFE"), std::string("\x80"), std::string("\xC3"), std::string("ok\xC3\xA9\xE0\x80\x80")})
        CHECK(valid_utf8(json_string(bytes)));
}

TEST_CASE("messages: the report of a configuration whose path is not UTF-8 is valid UTF-8") {
    pide_test::Scratch scratch("pide_gains_report_utf8");
    const std::string config = scratch / "plant\xFF\xE2.conf";
    pide_test::write_bytes(config, "c = 0\nf = 0\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\ngrid = 8\n");
    const pide_test::CliRun run =
        pide_test::run_gains_gen({"--config", config, "--out", scratch / "g.hpp", "--report", scratch / "r.json"});
    REQUIRE(run.exit_code == 0);
    const std::string report = pide_test::read_bytes(scratch.path / "r.json");
    CHECK(valid_utf8(report));
    CHECK(contains(report, "plant\\u00ff\\u00e2.conf\","));
}
