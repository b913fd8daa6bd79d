// gains_gen: plant configuration -> constexpr gains header (+ CSV tables, JSON report).
//
// The configuration is read and its table budget checked (before the kernel
// solve); everything is computed in memory; then each output is written to a
// temporary and renamed. On any failure every requested output is removed,
// so no partial or stale file survives an error. Before anything is read or
// removed, outputs that are an input (the configuration or a table file it
// names) or another output are refused: removing or replacing them would
// destroy the input.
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

/// An output file and the option that names it.
struct Output {
    std::string option;
    std::filesystem::path path;
};

std::vector<Output> requested_outputs(const cli::Options& options) {
    std::vector<Output> outputs{{"--out", options.header_path}};
    if (options.report_path) outputs.push_back({"--report", *options.report_path});
    if (options.csv_directory)
        for (const std::string& name : gains::csv_file_names())
            outputs.push_back({"--csv", std::filesystem::path(*options.csv_directory) / name});
    return outputs;
}

/// Whether a and b name the same file: the same existing file (hard links
/// included), or the same path once made absolute and normalized.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code error;
    if (std::filesystem::equivalent(a, b, error) && !error) return true;
    const auto canonical_a = std::filesystem::weakly_canonical(std::filesystem::absolute(a, error), error);
    if (error) return false;
    const auto canonical_b = std::filesystem::weakly_canonical(std::filesystem::absolute(b, error), error);
    return !error && canonical_a == canonical_b;
}

/// The first collision of an output with an input or with another output, as
/// a message; empty when there is none.
std::string output_collision(const cli::Options& options, const std::vector<Output>& outputs) {
    std::vector<std::pair<std::string, std::filesystem::path>> inputs{{"the configuration", options.config_path}};
    for (const auto& table : gains::named_table_files(options.config_path))
        inputs.emplace_back("a table file the configuration names", table);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const Output& output = outputs[i];
        const std::string named = "option '" + output.option + "': output '" + output.path.string() + "'";
        for (const auto& [what, input] : inputs)
            if (same_file(output.path, input))
                return named + " is " + what + " ('" + input.string() + "'); refusing to overwrite an input";
        for (std::size_t j = 0; j < i; ++j)
            if (same_file(output.path, outputs[j].path))
                return named + " is also the output of option '" + outputs[j].option + "' ('" +
                       outputs[j].path.string() + "')";
    }
    return {};
}

void remove_outputs(const std::vector<Output>& outputs) {
    for (const auto& [option, path] : outputs) {
        std::error_code ignored;
        if (std::filesystem::is_regular_file(path, ignored)) std::filesystem::remove(path, ignored);
    }
}

int fail(const std::vector<Output>& outputs, const std::string& message, int exit_code) {
    remove_outputs(outputs);
    std::cerr << "gains_gen: error: " << message << '\n';
    return exit_code;
}

int run(const cli::Options& options) {
    const auto outputs = requested_outputs(options);
    if (const std::string collision = output_collision(options, outputs); !collision.empty()) {
        std::cerr << "gains_gen: error: " << collision << '\n';
        return cli::kExitUsage;
    }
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
        summary = gains::generation_summary(generated);
    } catch (const gains::NumericalError& error) {
        return fail(outputs, error.what(), cli::kExitNumerical);
    } catch (const gains::ConfigError& error) {
        return fail(outputs, error.what(), cli::kExitUsage);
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
