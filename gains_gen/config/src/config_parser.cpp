// parse_config: the entries of the file, then each key of the table
// (pide/gains/config_keys.hpp) read by its producer in the table's order, then
// the checks of the whole plant.
#include "key_producers.hpp"
#include "pide/gains/config_keys.hpp"
#include "pide/gains/table_file.hpp"

namespace pide::gains {

Config parse_config(std::string_view text, std::string_view source_name) {
    const ConfigEntries file(text, source_name);
    Config config;
    config.source_path = file.source();
    for (const ConfigKey& key : config_keys()) key.produce(KeyReader(file, key.name), config);
    check_plant(file, config);
    for (const auto& [key, entry] : file.all()) config.key_sites.emplace(key, Config::KeySite{entry.line, entry.value});
    return config;
}

std::string read_config_file(const std::filesystem::path& path) {
    try {
        return read_text_file(path, FileKind::any);
    } catch (const TableError& error) {
        throw ConfigError(path.string() + ": " + error.what());
    }
}

Config load_config(const std::filesystem::path& path) { return parse_config(read_config_file(path), path.string()); }

std::vector<std::filesystem::path> named_table_files(std::string_view text, std::string_view source_name) {
    std::vector<std::filesystem::path> tables;
    text::Lines lines(text);
    std::size_t line = 0;
    while (auto raw = next_line(lines, line))
        if (raw->key && (*raw->key == "c_table" || *raw->key == "f_table") && !raw->value.empty())
            tables.push_back(resolve_table(source_name, std::string(raw->value)));
    return tables;
}

}  // namespace pide::gains
