#include "c_api_output.hpp"

#include "pide/gains/c_api_writer.hpp"

namespace pide::gains_cli {

namespace {

std::filesystem::path absolute_normal(const std::filesystem::path& path) {
    return std::filesystem::absolute(path).lexically_normal();
}

/// The #include path of target from a file at source.
std::string include_path(const std::filesystem::path& source, const std::filesystem::path& target) {
    const std::filesystem::path relative =
        absolute_normal(target).lexically_relative(absolute_normal(source).parent_path());
    return (relative.empty() ? absolute_normal(target) : relative).generic_string();
}

}  // namespace

std::string c_api_prefix(const Options& options, const pide::gains::Config& config) {
    return options.c_prefix ? *options.c_prefix : pide::gains::default_c_prefix(config);
}

std::string c_api_problem(const Options& options, const pide::gains::Config& config) {
    const std::string prefix = c_api_prefix(options, config);
    const std::string problem = pide::gains::c_prefix_problem(prefix);
    if (problem.empty()) return {};
    if (options.c_prefix) return "option '--c-prefix': value '" + prefix + "': " + problem;
    return options.config_path + ": the C prefix '" + prefix + "' of namespace '" + config.name_space +
           "' cannot be used: " + problem + "; give one with --c-prefix NAME";
}

std::vector<std::pair<std::filesystem::path, std::string>> c_api_outputs(const Options& options,
                                                                         const pide::gains::Generated& generated) {
    const std::filesystem::path header = *options.c_header_path;
    const std::filesystem::path source = *options.c_source_path;
    const pide::gains::CApiFiles files =
        pide::gains::c_api_files(generated, {c_api_prefix(options, generated.config), include_path(source, header),
                                             include_path(source, options.header_path)});
    return {{header, files.header}, {source, files.source}};
}

}  // namespace pide::gains_cli
