// pide/gains/config_keys.hpp - the keys of the configuration file, as one table.
//
// Each row is a key's name, its producer (which reads the key's value into
// pide::gains::Config, checks it, and checks it against the keys read before it)
// and its documentation: the value and default cells of the key's row in
// docs/reference.md, which a test compares with this table row by row.
//
//     parse_config: the entries of the file (a key not in the table is an error
//                   suggesting the nearest name) -> each row's producer, in the
//                   table's order -> the checks of the whole plant (c, f)
//
// So the table's order is the order of the reads: a producer may use what the
// rows above it produced (saturation is checked at the `scalar` of the header).
// Adding a key: its row (src/config_keys.cpp), its producer (declared in
// src/key_producers.hpp, defined in the src/*_keys.cpp of its concern), its field
// in Config, its row in docs/reference.md and a test of its values; a key that
// changes the header also enters the canonical form of the digest (emit/src/digest.cpp).
#pragma once

#include <span>
#include <string_view>

namespace pide::gains {

struct Config;
class KeyReader;  ///< one key of a file as its producer reads it (src/key_reader.hpp)

struct ConfigKeyDoc {
    std::string_view value;          ///< what the value is, its bounds and meaning
    std::string_view default_value;  ///< the default, or when the key is required
};

struct ConfigKey {
    std::string_view name;
    /// Reads the key (set or not) into config; throws ConfigError naming the key.
    void (*produce)(const KeyReader& key, Config& config);
    ConfigKeyDoc doc;
};

/// Every key, in the order parse_config reads them.
std::span<const ConfigKey> config_keys();

/// The names of config_keys(), in the same order.
std::span<const std::string_view> config_key_names();

}  // namespace pide::gains
