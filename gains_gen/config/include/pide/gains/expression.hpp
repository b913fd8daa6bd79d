// pide/gains/expression.hpp - the expression language of configuration files.
//
// Grammar (whitespace between tokens is ignored):
//
//     sum     := product (('+' | '-') product)*
//     product := unary (('*' | '/') unary)*
//     unary   := ('-' | '+') unary | power
//     power   := atom ('^' unary)?            right associative: 2^3^2 = 2^9, -x^2 = -(x^2)
//     atom    := number | name | name '(' sum (',' sum)* ')' | '(' sum ')'
//
// Numbers: 3, 0.5, .5, 1e-3, 2.5E+2. Names: the variables the caller allows
// (x, or x and y), the constants pi and e, and the functions sin cos tan exp
// log sqrt abs sinh cosh tanh (one argument) and pow min max (two).
//
// A compiled expression is a postfix program evaluated on a fixed-size stack
// whose depth is known at compile time:
//
//     "exp(x + y^2)"  ->  [x] [y] [2] [^] [+] [exp]      stack depth 3
//
// Errors carry the 1-based column of the offending token.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pide::gains {

class ExpressionError : public std::runtime_error {
public:
    ExpressionError(std::size_t column, const std::string& message);
    std::size_t column() const noexcept { return column_; }
    const std::string& message() const noexcept { return message_; }

private:
    std::size_t column_;
    std::string message_;
};

/// Which of the variables x and y an expression may use.
enum class Variables { x, x_and_y };

struct ExpressionProgram;

/// An immutable compiled expression; cheap to copy (shared program).
class Expression {
public:
    /// Throws ExpressionError on a syntax error, an unknown function or an
    /// unknown (or disallowed) variable.
    static Expression compile(std::string_view text, Variables allowed);

    double operator()(double x, double y = 0.0) const noexcept;

private:
    explicit Expression(std::shared_ptr<const ExpressionProgram> program);
    std::shared_ptr<const ExpressionProgram> program_;
};

}  // namespace pide::gains
