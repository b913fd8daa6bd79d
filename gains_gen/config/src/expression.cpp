#include "pide/gains/expression.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include "text.hpp"

namespace pide::gains {

namespace {

using text::quoted;

enum class Op : unsigned char {
    constant,
    var_x,
    var_y,
    add,
    sub,
    mul,
    div,
    power,
    negate,
    sin,
    cos,
    tan,
    exp,
    log,
    sqrt,
    abs,
    sinh,
    cosh,
    tanh,
    pow,
    min,
    max,
};

struct Instruction {
    Op op;
    double value;
};

constexpr std::size_t kMaxStackDepth = 64;
constexpr std::size_t kMaxNesting = 200;

/// What the character at text[at] that no token starts with is: the whole
/// UTF-8 character and its code point, or the byte when it is not UTF-8 or a
/// control character.
std::string unexpected_character(std::string_view text, std::size_t at) {
    char32_t code = 0;
    const std::size_t length = utf8::sequence_length(text, at, &code);
    const auto byte = static_cast<unsigned>(static_cast<unsigned char>(text[at]));
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", byte);
    if (length == 0) return std::string("unexpected byte ") + hex + " (not UTF-8)";
    if (length == 1 && (byte < 0x20 || byte == 0x7F))
        return std::string("unexpected byte ") + hex + " (a control character)";
    if (length == 1) return "unexpected character '" + std::string(1, text[at]) + "'";
    return "unexpected character '" + std::string(text.substr(at, length)) + "' (" + utf8::code_point_name(code) + ")";
}

struct FunctionName {
    std::string_view name;
    Op op;
    std::size_t arity;
};

constexpr std::array<FunctionName, 13> kFunctions{{
    {"sin", Op::sin, 1},
    {"cos", Op::cos, 1},
    {"tan", Op::tan, 1},
    {"exp", Op::exp, 1},
    {"log", Op::log, 1},
    {"sqrt", Op::sqrt, 1},
    {"abs", Op::abs, 1},
    {"sinh", Op::sinh, 1},
    {"cosh", Op::cosh, 1},
    {"tanh", Op::tanh, 1},
    {"pow", Op::pow, 2},
    {"min", Op::min, 2},
    {"max", Op::max, 2},
}};

enum class TokenKind { number, name, symbol, end };

struct Token {
    TokenKind kind;
    std::string_view text;
    std::size_t column;  // 1-based
    double number = 0.0;
};

class Parser {
public:
    Parser(std::string_view text, Variables allowed) : text_(text), allowed_(allowed) { advance(); }

    std::vector<Instruction> parse() {
        if (current_.kind == TokenKind::end) throw ExpressionError(1, "empty expression");
        parse_sum();
        if (current_.kind != TokenKind::end)
            throw ExpressionError(current_.column, "unexpected " + quoted(current_.text));
        return std::move(program_);
    }

private:
    bool is_symbol(char c) const { return current_.kind == TokenKind::symbol && current_.text[0] == c; }

    void expect(char c, std::string_view context) {
        if (!is_symbol(c)) {
            const std::string found = current_.kind == TokenKind::end ? "end of expression" : quoted(current_.text);
            throw ExpressionError(current_.column,
                                  "expected '" + std::string(1, c) + "' " + std::string(context) + ", found " + found);
        }
        advance();
    }

    void advance() {
        while (position_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[position_]))) ++position_;
        const std::size_t start = position_;
        const std::size_t column = start + 1;
        if (start == text_.size()) {
            current_ = {TokenKind::end, {}, column};
            return;
        }
        const char c = text_[start];
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            std::size_t end = start;
            while (end < text_.size()) {
                const char d = text_[end];
                if (std::isdigit(static_cast<unsigned char>(d)) || d == '.' ||
                    std::isalpha(static_cast<unsigned char>(d)) || d == '_') {
                    ++end;
                } else if ((d == '+' || d == '-') && (text_[end - 1] == 'e' || text_[end - 1] == 'E')) {
                    ++end;
                } else {
                    break;
                }
            }
            const std::string_view word = text_.substr(start, end - start);
            double value = 0.0;
            const auto [last, error] = std::from_chars(word.data(), word.data() + word.size(), value);
            if (error == std::errc::result_out_of_range && last == word.data() + word.size())
                throw ExpressionError(column, "number " + quoted(word) + " is " + text::range_problem(word));
            if (error != std::errc() || last != word.data() + word.size() || !std::isfinite(value))
                throw ExpressionError(column, "malformed number " + quoted(word));
            current_ = {TokenKind::number, word, column, value};
            position_ = end;
            return;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            std::size_t end = start;
            while (end < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[end])) || text_[end] == '_'))
                ++end;
            current_ = {TokenKind::name, text_.substr(start, end - start), column};
            position_ = end;
            return;
        }
        if (std::string_view("+-*/^(),").find(c) != std::string_view::npos) {
            current_ = {TokenKind::symbol, text_.substr(start, 1), column};
            position_ = start + 1;
            return;
        }
        throw ExpressionError(column, unexpected_character(text_, start));
    }

    void emit(Op op, double value = 0.0) { program_.push_back({op, value}); }

    void enter(std::size_t column) {
        if (++nesting_ > kMaxNesting) throw ExpressionError(column, "expression nested too deeply");
    }

    void parse_sum() {
        enter(current_.column);
        parse_product();
        while (is_symbol('+') || is_symbol('-')) {
            const Op op = current_.text[0] == '+' ? Op::add : Op::sub;
            advance();
            parse_product();
            emit(op);
        }
        --nesting_;
    }

    void parse_product() {
        parse_unary();
        while (is_symbol('*') || is_symbol('/')) {
            const Op op = current_.text[0] == '*' ? Op::mul : Op::div;
            advance();
            parse_unary();
            emit(op);
        }
    }

    void parse_unary() {
        enter(current_.column);
        if (is_symbol('-')) {
            advance();
            parse_unary();
            emit(Op::negate);
        } else if (is_symbol('+')) {
            advance();
            parse_unary();
        } else {
            parse_atom();
            if (is_symbol('^')) {
                advance();
                parse_unary();
                emit(Op::power);
            }
        }
        --nesting_;
    }

    void parse_atom() {
        const Token token = current_;
        switch (token.kind) {
        case TokenKind::number:
            advance();
            emit(Op::constant, token.number);
            return;
        case TokenKind::name:
            advance();
            if (is_symbol('(')) {
                parse_call(token);
            } else {
                parse_name(token);
            }
            return;
        case TokenKind::symbol:
            if (token.text[0] == '(') {
                advance();
                parse_sum();
                expect(')', "to close the parenthesis");
                return;
            }
            throw ExpressionError(token.column, "unexpected " + quoted(token.text));
        case TokenKind::end: throw ExpressionError(token.column, "unexpected end of expression");
        }
    }

    void parse_name(const Token& token) {
        if (token.text == "pi") return emit(Op::constant, std::numbers::pi);
        if (token.text == "e") return emit(Op::constant, std::numbers::e);
        if (token.text == "x") return emit(Op::var_x);
        if (token.text == "y" && allowed_ == Variables::x_and_y) return emit(Op::var_y);
        for (const FunctionName& function : kFunctions)
            if (function.name == token.text)
                throw ExpressionError(token.column,
                                      "function " + quoted(token.text) + " needs arguments in parentheses");
        const std::string allowed = allowed_ == Variables::x ? "x" : "x and y";
        throw ExpressionError(token.column,
                              "unknown variable " + quoted(token.text) + " (allowed: " + allowed + ", pi, e)");
    }

    void parse_call(const Token& token) {
        const FunctionName* function = nullptr;
        for (const FunctionName& candidate : kFunctions)
            if (candidate.name == token.text) function = &candidate;
        if (function == nullptr) throw ExpressionError(token.column, "unknown function " + quoted(token.text));
        advance();  // '('
        std::size_t arguments = 0;
        if (!is_symbol(')')) {
            parse_sum();
            ++arguments;
            while (is_symbol(',')) {
                advance();
                parse_sum();
                ++arguments;
            }
        }
        if (arguments != function->arity)
            throw ExpressionError(token.column, "function '" + std::string(token.text) + "' takes " +
                                                    std::to_string(function->arity) + " argument" +
                                                    (function->arity == 1 ? "" : "s") + ", given " +
                                                    std::to_string(arguments));
        expect(')', "to close the argument list of '" + std::string(token.text) + "'");
        emit(function->op);
    }

    std::string_view text_;
    Variables allowed_;
    std::size_t position_ = 0;
    std::size_t nesting_ = 0;
    Token current_{TokenKind::end, {}, 1};
    std::vector<Instruction> program_;
};

std::size_t stack_depth(const std::vector<Instruction>& program) {
    std::size_t depth = 0;
    std::size_t deepest = 0;
    for (const Instruction& instruction : program) {
        switch (instruction.op) {
        case Op::constant:
        case Op::var_x:
        case Op::var_y: ++depth; break;
        case Op::add:
        case Op::sub:
        case Op::mul:
        case Op::div:
        case Op::power:
        case Op::pow:
        case Op::min:
        case Op::max: --depth; break;
        default: break;
        }
        if (depth > deepest) deepest = depth;
    }
    return deepest;
}

}  // namespace

struct ExpressionProgram {
    std::vector<Instruction> code;
};

ExpressionError::ExpressionError(std::size_t column, const std::string& message)
    : std::runtime_error("column " + std::to_string(column) + ": " + message), column_(column), message_(message) {}

Expression::Expression(std::shared_ptr<const ExpressionProgram> program) : program_(std::move(program)) {}

Expression Expression::compile(std::string_view text, Variables allowed) {
    auto program = std::make_shared<ExpressionProgram>();
    program->code = Parser(text, allowed).parse();
    if (stack_depth(program->code) > kMaxStackDepth)
        throw ExpressionError(1,
                              "expression needs more than " + std::to_string(kMaxStackDepth) + " intermediate values");
    return Expression(std::move(program));
}

double Expression::operator()(double x, double y) const noexcept {
    std::array<double, kMaxStackDepth> stack;
    std::size_t top = 0;  // number of values on the stack
    for (const Instruction& instruction : program_->code) {
        switch (instruction.op) {
        case Op::constant: stack[top++] = instruction.value; break;
        case Op::var_x: stack[top++] = x; break;
        case Op::var_y: stack[top++] = y; break;
        case Op::add:
            --top;
            stack[top - 1] += stack[top];
            break;
        case Op::sub:
            --top;
            stack[top - 1] -= stack[top];
            break;
        case Op::mul:
            --top;
            stack[top - 1] *= stack[top];
            break;
        case Op::div:
            --top;
            stack[top - 1] /= stack[top];
            break;
        case Op::power:
        case Op::pow:
            --top;
            stack[top - 1] = std::pow(stack[top - 1], stack[top]);
            break;
        case Op::min:
            --top;
            stack[top - 1] = std::fmin(stack[top - 1], stack[top]);
            break;
        case Op::max:
            --top;
            stack[top - 1] = std::fmax(stack[top - 1], stack[top]);
            break;
        case Op::negate: stack[top - 1] = -stack[top - 1]; break;
        case Op::sin: stack[top - 1] = std::sin(stack[top - 1]); break;
        case Op::cos: stack[top - 1] = std::cos(stack[top - 1]); break;
        case Op::tan: stack[top - 1] = std::tan(stack[top - 1]); break;
        case Op::exp: stack[top - 1] = std::exp(stack[top - 1]); break;
        case Op::log: stack[top - 1] = std::log(stack[top - 1]); break;
        case Op::sqrt: stack[top - 1] = std::sqrt(stack[top - 1]); break;
        case Op::abs: stack[top - 1] = std::fabs(stack[top - 1]); break;
        case Op::sinh: stack[top - 1] = std::sinh(stack[top - 1]); break;
        case Op::cosh: stack[top - 1] = std::cosh(stack[top - 1]); break;
        case Op::tanh: stack[top - 1] = std::tanh(stack[top - 1]); break;
        }
    }
    return stack[0];
}

}  // namespace pide::gains
