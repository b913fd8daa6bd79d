// The expression language against the C++ standard library, and its errors.
#include "pide/gains/expression.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

using pide::gains::Expression;
using pide::gains::ExpressionError;
using pide::gains::Variables;

double eval(const std::string& text, double x = 0.3, double y = 0.7) {
    return Expression::compile(text, Variables::x_and_y)(x, y);
}

std::size_t error_column(const std::string& text, Variables allowed = Variables::x_and_y) {
    try {
        (void)Expression::compile(text, allowed);
    } catch (const ExpressionError& error) {
        return error.column();
    }
    FAIL("no error for '" << text << "'");
    return 0;
}

std::string error_message(const std::string& text, Variables allowed = Variables::x_and_y) {
    try {
        (void)Expression::compile(text, allowed);
    } catch (const ExpressionError& error) {
        return error.what();
    }
    FAIL("no error for '" << text << "'");
    return {};
}

}  // namespace

TEST_CASE("expression: numbers in every written form") {
    CHECK(eval("3") == 3.0);
    CHECK(eval("0.5") == 0.5);
    CHECK(eval(".25") == 0.25);
    CHECK(eval("1e-3") == 1e-3);
    CHECK(eval("2.5E+2") == 250.0);
    CHECK(eval("7e2") == 700.0);
}

TEST_CASE("expression: precedence and associativity") {
    CHECK(eval("1 + 2 * 3") == 7.0);
    CHECK(eval("(1 + 2) * 3") == 9.0);
    CHECK(eval("2 ^ 3 ^ 2") == 512.0);
    CHECK(eval("-2 ^ 2") == -4.0);
    CHECK(eval("2 ^ -1") == 0.5);
    CHECK(eval("8 / 4 / 2") == 1.0);
    CHECK(eval("10 - 4 - 3") == 3.0);
    CHECK(eval("2 * -3") == -6.0);
    CHECK(eval("--2") == 2.0);
    CHECK(eval("+x") == 0.3);
}

TEST_CASE("expression: variables and constants") {
    CHECK(eval("x", 0.25, 0.5) == 0.25);
    CHECK(eval("y", 0.25, 0.5) == 0.5);
    CHECK(eval("pi") == std::numbers::pi);
    CHECK(eval("e") == std::numbers::e);
    CHECK(Expression::compile("x * x", Variables::x)(3.0) == 9.0);
}

TEST_CASE("expression: every function against the standard library") {
    const double x = 0.3, y = 0.7;
    CHECK(eval("sin(x)") == std::sin(x));
    CHECK(eval("cos(x)") == std::cos(x));
    CHECK(eval("tan(x)") == std::tan(x));
    CHECK(eval("exp(x)") == std::exp(x));
    CHECK(eval("log(x)") == std::log(x));
    CHECK(eval("sqrt(x)") == std::sqrt(x));
    CHECK(eval("abs(x - y)") == std::fabs(x - y));
    CHECK(eval("sinh(x)") == std::sinh(x));
    CHECK(eval("cosh(x)") == std::cosh(x));
    CHECK(eval("tanh(x)") == std::tanh(x));
    CHECK(eval("pow(x, y)") == std::pow(x, y));
    CHECK(eval("x ^ y") == std::pow(x, y));
    CHECK(eval("min(x, y)") == x);
    CHECK(eval("max(x, y)") == y);
}

TEST_CASE("expression: the paper's plant") {
    for (double x = 0.0; x <= 1.0; x += 0.125) {
        for (double y = x; y <= 1.0; y += 0.125) {
            CHECK(eval("exp(x + y^2)", x, y) == std::exp(x + y * y));
            CHECK(eval("sin(pi * x)", x, y) == std::sin(std::numbers::pi * x));
        }
    }
}

TEST_CASE("expression: syntax errors carry the column") {
    CHECK(error_column("sin(x") == 6);  // end of text, ')' missing
    CHECK(error_column("1 + * 2") == 5);
    CHECK(error_column("(x + 1") == 7);
    CHECK(error_column("x + 1)") == 6);
    CHECK(error_column("x $ 2") == 3);
    CHECK(error_column("2 x") == 3);
    CHECK(error_column("") == 1);
    CHECK(error_column("   ") == 1);
    CHECK(error_column("x +") == 4);
    CHECK(error_message("sin(x").find("expected ')'") != std::string::npos);
}

TEST_CASE("expression: malformed numbers") {
    CHECK(error_column("1e") == 1);
    CHECK(error_column("x + 1.2.3") == 5);
    CHECK(error_column("2x") == 1);
    CHECK(error_column("1e+") == 1);
    CHECK(error_column("1e999") == 1);  // overflows to infinity
    CHECK(error_message("x + 1.2.3").find("malformed number '1.2.3'") != std::string::npos);
    CHECK(error_message("x + 1e999").find("number '1e999' is out of range: overflows double") != std::string::npos);
    CHECK(error_message("1e-400 * x").find("number '1e-400' is out of range: underflows double") != std::string::npos);
    CHECK(error_column("2 * 1e-400") == 5);
}

TEST_CASE("expression: unknown functions and variables") {
    CHECK(error_column("1 + foo(x)") == 5);
    CHECK(error_message("1 + foo(x)").find("unknown function 'foo'") != std::string::npos);
    CHECK(error_column("x + z") == 5);
    CHECK(error_message("x + z").find("unknown variable 'z'") != std::string::npos);
    CHECK(error_column("sin(y)", Variables::x) == 5);
    CHECK(error_message("sin(y)", Variables::x).find("unknown variable 'y'") != std::string::npos);
    CHECK(error_message("sin + 1").find("needs arguments") != std::string::npos);
}

TEST_CASE("expression: wrong argument counts") {
    CHECK(error_message("pow(x)").find("takes 2 arguments, given 1") != std::string::npos);
    CHECK(error_message("sin(x, y)").find("takes 1 argument, given 2") != std::string::npos);
    CHECK(error_message("max()").find("given 0") != std::string::npos);
    CHECK(error_column("1 + min(1, 2, 3)") == 5);
}

TEST_CASE("expression: nesting limits are errors, not crashes") {
    std::string deep(500, '(');
    deep += "x";
    deep += std::string(500, ')');
    CHECK(error_message(deep).find("nested too deeply") != std::string::npos);
    std::string left = "x";
    for (int i = 0; i < 60; ++i) left = "(" + left + ") + x";
    CHECK(eval(left, 1.0, 0.0) == 61.0);
    std::string right = "x";
    for (int i = 0; i < 70; ++i) right = "x + (" + right + ")";
    CHECK(error_message(right).find("intermediate values") != std::string::npos);
}
