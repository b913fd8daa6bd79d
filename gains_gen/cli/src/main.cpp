// gains_gen: plant configuration -> constexpr gains header (+ CSV tables, JSON report).
//
// The configuration is read and its table budget checked (before the kernel
// solve); everything is computed in memory; then each output is written to a
// temporary and renamed. On any failure every requested output is removed,
// so no partial or stale file survives an error.
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "options.hpp"
#include "pide/gains/gains.hpp"

namespace {

namespace cli = pide::gains_cli;
namespace gains = pide::gains;

std::vector<std::filesystem::path> requested_outputs(const cli::Options& options) {
    std::vector<std::filesystem::path> paths{options.header_path};
    if (options.report_path) paths.emplace_back(*options.report_path);
    if (options.csv_directory)
        for (const char* name : {"J1.csv", "G1.csv", "J0.csv", "K.csv", "J.csv"})
            paths.push_back(std::filesystem::path(*options.csv_directory) / name);
    return paths;
}

void remove_outputs(const std::vector<std::filesystem::path>& paths) {
    for (const auto& path : paths) {
        std::error_code ignored;
        if (std::filesystem::is_regular_file(path, ignored)) std::filesystem::remove(path, ignored);
    }
}

int fail(const std::vector<std::filesystem::path>& outputs, const std::string& message, int exit_code) {
    remove_outputs(outputs);
    std::cerr << "gains_gen: error: " << message << '\n';
    return exit_code;
}

int run(const cli::Options& options) {
    const auto outputs = requested_outputs(options);
    gains::Config config;
    try {
        config = gains::load_config(options.config_path);
        gains::check_table_budget(config);
    } catch (const gains::ConfigError& error) {
        return fail(outputs, error.what(), cli::kExitUsage);
    }
    std::vector<std::pair<std::filesystem::path, std::string>> files;
    std::string summary;
    try {
        const gains::Generated generated = gains::generate(config);
        files.emplace_back(options.header_path, gains::header_text(generated));
        if (options.report_path) files.emplace_back(*options.report_path, gains::report_json(generated));
        if (options.csv_directory)
            for (auto& [name, text] : gains::csv_files(generated))
                files.emplace_back(std::filesystem::path(*options.csv_directory) / name, std::move(text));
        const gains::TableSizes sizes = *gains::table_sizes(config);
        summary = "grid " + std::to_string(generated.solve.grid) + ", relative error estimate " +
                  gains::shortest_decimal(generated.solve.error_estimate) + ", " + std::to_string(sizes.entries()) +
                  " table entries, " + std::to_string(gains::law_shape(config).tap_count()) + " taps per step, " +
                  std::to_string(sizes.bytes()) + " of " + std::to_string(config.max_table_bytes) + " table bytes";
    } catch (const gains::NumericalError& error) {
        return fail(outputs, error.what(), cli::kExitNumerical);
    } catch (const std::exception& error) {
        return fail(outputs, options.config_path + ": numerical failure: " + error.what(), cli::kExitNumerical);
    }
    try {
        for (const auto& [path, text] : files) gains::write_file_atomic(path, text);
    } catch (const gains::OutputError& error) {
        return fail(outputs, error.what(), cli::kExitUsage);
    }
    std::cout << "gains_gen: wrote " << options.header_path << " (" << summary << ")\n";
    return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    cli::Options options;
    try {
        options = cli::parse_options(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const cli::UsageError& error) {
        std::cerr << "gains_gen: error: " << error.what() << '\n' << cli::usage_text();
        return cli::kExitUsage;
    }
    if (options.help) {
        std::cout << cli::usage_text();
        return cli::kExitOk;
    }
    return run(options);
}
