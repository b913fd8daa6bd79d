// Table interpolation (exactness on cubics, measured order) and table files.
#include "pide/gains/config.hpp"
#include "pide/gains/spline.hpp"
#include "pide/gains/table_file.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using pide::gains::BicubicSpline;
using pide::gains::CubicSpline;
using pide::gains::TableError;

double cubic(double x) { return 2.0 - 3.0 * x + 0.5 * x * x + 4.0 * x * x * x; }
double cubic_y(double y) { return 1.0 + y - 2.0 * y * y * y; }

std::string table_error(const std::string& contents, bool matrix) {
    try {
        if (matrix)
            (void)pide::gains::parse_f_table(contents, "t.csv");
        else
            (void)pide::gains::parse_c_table(contents, "t.csv");
    } catch (const TableError& error) {
        return error.what();
    }
    FAIL("no TableError for:\n" << contents);
    return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("spline: a cubic is reproduced exactly on uneven knots") {
    const std::vector<double> knots{0.0, 0.07, 0.2, 0.5, 0.55, 0.8, 1.0};
    std::vector<double> values;
    for (double x : knots) values.push_back(cubic(x));
    const CubicSpline spline(knots, values);
    for (double x = -0.1; x <= 1.1; x += 0.01) CHECK(spline(x) == doctest::Approx(cubic(x)).epsilon(1e-12));
}

TEST_CASE("spline: fourth order on smooth data") {
    const auto max_error = [](std::size_t n) {
        std::vector<double> knots, values;
        for (std::size_t i = 0; i <= n; ++i) {
            knots.push_back(static_cast<double>(i) / static_cast<double>(n));
            values.push_back(std::sin(3.0 * knots.back()));
        }
        const CubicSpline spline(knots, values);
        double error = 0.0;
        for (int k = 0; k <= 1000; ++k)
            error = std::max(error, std::fabs(spline(k / 1000.0) - std::sin(3.0 * k / 1000.0)));
        return error;
    };
    const double e10 = max_error(10), e20 = max_error(20), e40 = max_error(40);
    CHECK(std::log2(e10 / e20) > 3.7);
    CHECK(std::log2(e20 / e40) > 3.7);
    CHECK(e40 < 1e-6);
}

TEST_CASE("spline: bicubic reproduces a product of cubics") {
    const std::vector<double> xs{0.0, 0.2, 0.45, 0.6, 1.0}, ys{0.0, 0.3, 0.5, 0.9, 1.0};
    std::vector<double> values;
    for (double x : xs)
        for (double y : ys) values.push_back(cubic(x) * cubic_y(y) + x - y);
    const BicubicSpline spline(xs, ys, values);
    for (double x = 0.0; x <= 1.0; x += 0.05)
        for (double y = 0.0; y <= 1.0; y += 0.05)
            CHECK(spline(x, y) == doctest::Approx(cubic(x) * cubic_y(y) + x - y).epsilon(1e-12));
}

TEST_CASE("spline: too few or unordered knots are rejected") {
    CHECK_THROWS_AS(CubicSpline({0.0, 0.5, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
    CHECK_THROWS_AS(CubicSpline({0.0, 0.5, 0.5, 1.0}, {1.0, 2.0, 3.0, 4.0}), std::invalid_argument);
}

TEST_CASE("table files: c table with header row and comments") {
    const CubicSpline c =
        pide::gains::parse_c_table("# c\nx, c\n0,0\n0.25, 0.1875\n\n0.5,0.25\n0.75,0.1875\n1,0\n", "t.csv");
    for (double x = 0.0; x <= 1.0; x += 0.1) CHECK(c(x) == doctest::Approx(x * (1 - x)).epsilon(1e-12));
}

TEST_CASE("table files: errors name the table file and line") {
    CHECK(table_error("x,c\n0,0\n0.3,abc\n0.6,1\n1,0\n", false) == "t.csv:3: column 2: malformed number 'abc'");
    CHECK(table_error("0,0\n0.3,1,2\n0.6,1\n1,0\n", false) == "t.csv:2: expected 2 fields 'x,c', found 3");
    CHECK(contains(table_error("0,0\n0.6,1\n0.3,1\n1,0\n", false), "x knots must be strictly increasing"));
    CHECK(contains(table_error("0,0\n0.3,1\n0.6,1\n0.9,0\n", false), "x knots must cover [0, 1]"));
    CHECK(contains(table_error("0,0\n0.5,1\n1,0\n", false), "3 knots, at least 4 are needed"));
    CHECK(contains(table_error("x\\y,0,0.5,1\n0,1,1,1\n", true), "y knots (first row): 3 knots"));
    CHECK(table_error("x\\y,0,0.3,0.6,1\n0,1,1,1,1\n0.5,1,1,1\n", true) ==
          "t.csv:3: expected 5 fields (x and one value per y knot), found 4");
    CHECK(table_error("x\\y,0,0.3,0.6,1\n0,1,1,1,1\n0.3,1,1,1,1\n0.6,1,1,1,1\n1,1,1,nan,1\n", true) ==
          "t.csv:5: column 4: 'nan' is not a finite number");
    CHECK(contains(table_error("", true), "empty table"));
}

TEST_CASE("table files: a UTF-8 byte order mark, number-like first rows, numbers out of range") {
    const std::string bom = "\xEF\xBB\xBF";
    const std::string c_rows = "0,0\n0.25,0.1875\n0.5,0.25\n0.75,0.1875\n1,0\n";
    CHECK(pide::gains::parse_c_table(bom + "x,c\n" + c_rows, "t.csv")(0.5) == doctest::Approx(0.25));
    CHECK(pide::gains::parse_c_table(bom + c_rows, "t.csv")(0.5) == doctest::Approx(0.25));
    CHECK(pide::gains::parse_f_table(bom + "x\\y,0,0.3,0.6,1\n0,1,1,1,1\n0.3,1,1,1,1\n0.6,1,1,1,1\n1,1,1,1,1\n",
                                     "t.csv")(0.5, 0.7) == doctest::Approx(1.0));
    // A first row with a number-like cell is data, not a header: 'nan' is named, not dropped.
    CHECK(table_error("nan,0\n0.25,0.1875\n0.5,0.25\n0.75,0.1875\n1,0\n", false) ==
          "t.csv:1: column 1: 'nan' is not a finite number");
    CHECK(table_error("x,inf\n" + c_rows, false) == "t.csv:1: column 1: malformed number 'x'");
    CHECK(table_error("0,0\n0.25,-inf\n0.5,0.25\n0.75,0.1875\n1,0\n", false) ==
          "t.csv:2: column 2: '-inf' is not a finite number");
    CHECK(table_error("0,0\n0.25,1e-400\n0.5,0.25\n0.75,0.1875\n1,0\n", false) ==
          "t.csv:2: column 2: '1e-400' is out of range: underflows double (nonzero magnitudes below about 4.9e-324 "
          "round to 0)");
    CHECK(contains(table_error("0,0\n0.25,-1e400\n0.5,0.25\n0.75,0.1875\n1,0\n", false),
                   "t.csv:2: column 2: '-1e400' is out of range: overflows double"));
}

TEST_CASE("table files: plants given by tables through the configuration") {
    const std::string data = PIDE_GAINS_TEST_DATA_DIR;
    const pide::gains::Config config = pide::gains::load_config(data + "/tables.conf");
    for (double x = 0.0; x <= 1.0; x += 0.05) {
        CHECK(config.c(x) == doctest::Approx(x * (1 - x)).epsilon(1e-12));
        for (double y = x; y <= 1.0; y += 0.05)
            CHECK(config.f(x, y) == doctest::Approx((1 + x) * (2 - y)).epsilon(1e-12));
    }
    CHECK(config.c_text == "c_table.csv");
    CHECK(config.c_table_digest.has_value());
    CHECK(config.f_table_digest.has_value());
    REQUIRE(config.table_files.size() == 2);
    CHECK(config.table_files[0] == std::filesystem::path(data) / "c_table.csv");
}

TEST_CASE("table files: unreadable or malformed table files are configuration errors") {
    const std::string base = "f = 1\nD1 = 1\nD2 = 1\nperiod = 0.1\nsensors = 5\n";
    std::string message;
    try {
        (void)pide::gains::parse_config("c_table = missing.csv\n" + base, "/nonexistent_dir/plant.conf");
    } catch (const pide::gains::ConfigError& error) {
        message = error.what();
    }
    CHECK(contains(message,
                   "/nonexistent_dir/plant.conf:1: key 'c_table': value 'missing.csv': unreadable table file: "
                   "cannot read '/nonexistent_dir/missing.csv'"));
    const std::string data = PIDE_GAINS_TEST_DATA_DIR;
    try {
        (void)pide::gains::parse_config("c_table = small_float.conf\n" + base, data + "/plant.conf");
    } catch (const pide::gains::ConfigError& error) {
        message = error.what();
    }
    CHECK(contains(message, "plant.conf:1: key 'c_table': value 'small_float.conf': " + data +
                                "/small_float.conf:4: expected 2 fields 'x,c', found 1"));
    message.clear();
    try {
        (void)pide::gains::parse_config("f_table = .\nc = 0\nD1 = 1\nD2 = 1\nperiod = 0.1\nsensors = 5\n",
                                        data + "/plant.conf");
    } catch (const pide::gains::ConfigError& error) {
        message = error.what();
    }
    CHECK(contains(message, "plant.conf:1: key 'f_table': value '.': unreadable table file: cannot read '" + data +
                                "/.': it is a directory, not a file"));
}
