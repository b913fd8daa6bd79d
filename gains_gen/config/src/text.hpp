// Small text helpers shared by the configuration, expression and table parsers.
#pragma once

#include <cctype>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <string_view>

#include "pide/gains/utf8.hpp"

namespace pide::gains::text {

/// Characters of a key or value that messages echo: a longer one is cut.
inline constexpr std::size_t kEchoedCharacters = 80;

/// 'text', as error messages quote keys and values. Control characters and
/// bytes that are not UTF-8 are shown as \xNN (they would garble a terminal);
/// longer than kEchoedCharacters characters, only the first ones and the
/// length: 'abc...' (5000000 bytes). The cut never splits a character.
inline std::string quoted(std::string_view text) {
    std::string result(1, '\'');
    std::size_t at = 0;
    for (std::size_t characters = 0; at < text.size() && characters < kEchoedCharacters; ++characters) {
        const std::size_t length = utf8::sequence_length(text, at);
        const auto byte = static_cast<unsigned char>(text[at]);
        if (length == 0 || (length == 1 && (byte < 0x20 || byte == 0x7F) && byte != '\t')) {
            constexpr char digits[] = "0123456789ABCDEF";
            result += "\\x";
            result += digits[byte >> 4];
            result += digits[byte & 0xF];
            ++at;
        } else {
            result.append(text.substr(at, length));
            at += length;
        }
    }
    if (at == text.size()) return result + '\'';
    return result + "...' (" + std::to_string(text.size()) + " bytes)";
}

/// "SOURCE:LINE: key 'k': value 'v': what", the form of every configuration error.
inline std::string key_message(std::string_view source, std::size_t line, std::string_view key, std::string_view value,
                               std::string_view what) {
    std::string message(source);
    message += ':' + std::to_string(line) + ": key " + quoted(key) + ": value " + quoted(value) + ": ";
    message.append(what);
    return message;
}

/// text without a leading UTF-8 byte order mark (editors on Windows write one).
inline std::string_view without_bom(std::string_view text) {
    constexpr std::string_view bom = "\xEF\xBB\xBF";
    if (text.substr(0, bom.size()) == bom) text.remove_prefix(bom.size());
    return text;
}

/// The lines of a configuration or table file, numbered from 1: the one place
/// that splits them. A byte order mark at the start of the text is skipped;
/// a line ends at '\n' (a '\r' before it is left to trim()).
class Lines {
public:
    explicit Lines(std::string_view text) : rest_(without_bom(text)) {}

    /// The next line and its number; false after the last.
    bool next(std::string_view& line, std::size_t& number) {
        if (rest_.empty()) return false;
        const std::size_t end = rest_.find('\n');
        line = rest_.substr(0, end);
        rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end + 1);
        number = ++number_;
        return true;
    }

private:
    std::string_view rest_;
    std::size_t number_ = 0;
};

/// Why from_chars rejected `text` with result_out_of_range: "underflows double"
/// or "overflows double" (strtod gives 0 or HUGE_VAL then).
inline std::string range_problem(std::string_view text) {
    const std::string copy(text);
    const double value = std::strtod(copy.c_str(), nullptr);
    return value == 0.0 ? "out of range: underflows double (nonzero magnitudes below about 4.9e-324 round to 0)"
                        : "out of range: overflows double (magnitudes above about 1.8e308)";
}

/// text without leading and trailing white space.
inline std::string_view trim(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    return text;
}

}  // namespace pide::gains::text
