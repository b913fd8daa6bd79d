#include "pide/host_sim/option_values.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

#include "pide/plot/text_format.hpp"
#include "pide/sim/loop_setup.hpp"
#include "pide/sim/outlet_noise.hpp"
#include "pide/sim/plant_grid.hpp"

namespace pide::host_sim {

namespace {

bool utf8_continuation(char c) { return (static_cast<unsigned char>(c) & 0xc0) == 0x80; }

double parse_positive(std::string_view option, std::string_view text) {
    const double value = parse_number(option, text);
    if (!(value > 0.0)) fail_value(option, text, "must be > 0");
    return value;
}

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

/// message with every '...' quotation (a token the compiler echoes) cut as echoed() does.
std::string quotes_echoed(const std::string& message) {
    std::string out;
    std::size_t from = 0;
    while (true) {
        const auto open = message.find('\'', from);
        const auto close = open == std::string::npos ? open : message.find('\'', open + 1);
        if (close == std::string::npos) break;
        out += message.substr(from, open + 1 - from) +
               echoed(std::string_view(message).substr(open + 1, close - open - 1)) + "'";
        from = close + 1;
    }
    return out + message.substr(from);
}

/// The compiler's message about the text in x (s_as_x) in terms of s: the allowed
/// variables, and the token 's' where the compiler saw the x it became.
std::string message_in_s(const pide::gains::ExpressionError& error, std::string_view original) {
    std::string message = error.message();
    const auto replace = [&message](std::string_view from, std::string_view to) {
        if (const auto at = message.find(from); at != std::string::npos) message.replace(at, from.size(), to);
    };
    replace("(allowed: x, pi, e)", "(allowed: s, pi, e)");
    const std::size_t at = error.column() - 1;
    const bool token_is_s = at < original.size() && original[at] == 's' &&
                            (at + 1 == original.size() || !name_char(original[at + 1])) &&
                            (at == 0 || !name_char(original[at - 1]));
    if (token_is_s) replace("'x'", "'s'");
    return message;
}

/// The expression in s, as the same text in x (columns unchanged); x itself is refused.
std::string s_as_x(std::string_view text) {
    std::string out(text);
    std::size_t i = 0;
    while (i < out.size()) {
        if (std::isdigit(static_cast<unsigned char>(out[i])) || out[i] == '.') {
            while (i < out.size() && (std::isdigit(static_cast<unsigned char>(out[i])) || out[i] == '.')) ++i;
            if (i < out.size() && (out[i] == 'e' || out[i] == 'E')) {
                ++i;
                if (i < out.size() && (out[i] == '+' || out[i] == '-')) ++i;
            }
        } else if (name_start(out[i])) {
            const std::size_t begin = i;
            while (i < out.size() && name_char(out[i])) ++i;
            const std::string_view name = std::string_view(out).substr(begin, i - begin);
            if (name == "x") throw pide::gains::ExpressionError(begin + 1, "unknown variable 'x' (allowed: s, pi, e)");
            if (name == "s") out[begin] = 'x';
        } else {
            ++i;
        }
    }
    return out;
}

}  // namespace

void fail_value(std::string_view option, std::string_view value, std::string_view why) {
    throw UsageError("option " + echoed(option) + ": value '" + echoed(value) + "': " + std::string(why));
}

double parse_number(std::string_view option, std::string_view text) {
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc{} || ptr != end) fail_value(option, text, "not a number");
    if (!std::isfinite(value)) fail_value(option, text, "not a finite number");
    return value;
}

/// A number in (low, high].
double parse_in_range(std::string_view option, std::string_view text, double low, double high) {
    const double value = parse_number(option, text);
    if (!(value > low) || !(value <= high))
        fail_value(option, text,
                   "must be > " + pide::plot::compact_number(low) + " and at most " + pide::plot::compact_number(high));
    return value;
}

std::uint64_t parse_unsigned(std::string_view option, std::string_view text) {
    std::uint64_t value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc{} || ptr != end) fail_value(option, text, "not a non-negative integer");
    return value;
}

pide::gains::Expression parse_expression(std::string_view option, std::string_view text, bool in_s) {
    try {
        return pide::gains::Expression::compile(in_s ? s_as_x(text) : std::string(text), pide::gains::Variables::x);
    } catch (const pide::gains::ExpressionError& e) {
        fail_value(
            option, text,
            "column " + std::to_string(e.column()) + ": " + quotes_echoed(in_s ? message_in_s(e, text) : e.message()));
    }
}

pide::sim::Scenario parse_scenario(std::string_view text) {
    const auto& all = pide::sim::kScenarios;
    std::string expected;
    for (std::size_t i = 0; i < std::size(all); ++i) {
        if (text == all[i].word) return all[i].scenario;
        expected += (i == 0 ? "" : i + 1 == std::size(all) ? " or " : ", ") + std::string(all[i].word);
    }
    fail_value("--scenario", text, "expected " + expected);
}

double parse_true_d2(std::string_view name, std::string_view value) {
    const double d2 = parse_in_range(name, value, 0.0, pide::sim::kMaxTrueDelay);
    if (d2 * static_cast<double>(pide::sim::kMaxPlantGrid) < 1.0)
        fail_value(
            name, value,
            "must be at least 1/" + std::to_string(pide::sim::kMaxPlantGrid) + " (one step of the finest plant grid)");
    return d2;
}

std::size_t parse_plant_grid(std::string_view name, std::string_view value) {
    const std::uint64_t grid = parse_unsigned(name, value);
    if (grid < 2 || grid > pide::sim::kMaxPlantGrid)
        fail_value(name, value, "must be between 2 and " + std::to_string(pide::sim::kMaxPlantGrid));
    return static_cast<std::size_t>(grid);
}

double parse_noise_sigma(std::string_view name, std::string_view value) {
    const double sigma = parse_number(name, value);
    if (!(sigma >= 0.0) || !(sigma <= pide::sim::kMaxNoiseSigma))
        fail_value(
            name, value,
            "the standard deviation must be >= 0 and at most " + pide::plot::compact_number(pide::sim::kMaxNoiseSigma));
    return sigma;
}

std::string echoed(std::string_view value) {
    if (value.size() <= kEchoLength) return std::string(value);
    constexpr std::string_view gap = "...";
    std::size_t head = (kEchoLength - gap.size()) / 2;
    std::size_t tail_start = value.size() - (kEchoLength - gap.size() - head);
    while (head > 0 && utf8_continuation(value[head])) --head;
    while (tail_start < value.size() && utf8_continuation(value[tail_start])) ++tail_start;
    return std::string(value.substr(0, head)) + std::string(gap) + std::string(value.substr(tail_start));
}

std::vector<double> parse_range(std::string_view option, std::string_view text) {
    const auto first_colon = text.find(':');
    const auto second_colon = first_colon == std::string_view::npos ? first_colon : text.find(':', first_colon + 1);
    if (second_colon == std::string_view::npos || text.find(':', second_colon + 1) != std::string_view::npos) {
        fail_value(option, text, "expected first:last:count");
    }
    const double first = parse_number(option, text.substr(0, first_colon));
    const double last = parse_number(option, text.substr(first_colon + 1, second_colon - first_colon - 1));
    const std::uint64_t count = parse_unsigned(option, text.substr(second_colon + 1));
    if (count < 1 || count > 1000) fail_value(option, text, "count must be between 1 and 1000");
    if (count == 1 && first != last) fail_value(option, text, "a count of 1 needs first == last");
    std::vector<double> values;
    for (std::uint64_t k = 0; k < count; ++k) {
        values.push_back(count == 1 ? first
                                    : first + (last - first) * static_cast<double>(k) / static_cast<double>(count - 1));
    }
    return values;
}

std::vector<double> parse_positive_list(std::string_view option, std::string_view text) {
    std::vector<double> values;
    std::size_t begin = 0;
    while (true) {
        const auto comma = text.find(',', begin);
        const std::string_view item = text.substr(begin, comma == std::string_view::npos ? text.npos : comma - begin);
        if (item.empty()) fail_value(option, text, "empty list entry");
        values.push_back(parse_positive(option, item));
        if (comma == std::string_view::npos) break;
        begin = comma + 1;
    }
    return values;
}

}  // namespace pide::host_sim
