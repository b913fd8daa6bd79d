// Small text helpers shared by the configuration, expression and table parsers.
#pragma once

#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>

namespace pide::gains::text {

/// 'text', as error messages quote keys and values.
inline std::string quoted(std::string_view text) {
    std::string result(1, '\'');
    result.append(text);
    result += '\'';
    return result;
}

/// "SOURCE:LINE: key 'k': value 'v': what", the form of every configuration error.
inline std::string key_message(std::string_view source, std::size_t line, std::string_view key,
                               std::string_view value, std::string_view what) {
    std::string message(source);
    message += ':' + std::to_string(line) + ": key " + quoted(key) + ": value " + quoted(value) + ": ";
    message.append(what);
    return message;
}

/// text without leading and trailing white space.
inline std::string_view trim(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    return text;
}

}  // namespace pide::gains::text
