// gains_gen's command: plant configuration -> constexpr gains header (+ CSV tables, JSON report, C interface).
//
// The configuration is read and its table budget checked (before the kernel
// solve); everything is computed in memory; then the outputs replace the earlier
// ones as one journaled commit (pide/gains/commit_journal.hpp; journal
// HEADER.journal): every file is written as a scratch file beside its target, the
// journal is written, the earlier CSV files the new set does not have are
// removed, the files are renamed into place with the header last, the journal is
// removed. On any failure every requested output is removed (a commit of
// removals, the header last), so no partial or stale file survives an error.
// Each run first finishes a commit a killed run left (its journal) and removes
// the scratch files of its outputs that a killed run left; --repair does only
// that. Before anything is read, outputs that exist and are not regular files
// (a FIFO, a device such as /dev/null, a directory) are refused; the
// configuration is then read once, and before anything is removed, outputs that
// are an input (the configuration or a table file it names) or another output
// are refused: removing or replacing them would destroy the input.
#include "pide/gains_cli/app.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "c_api_output.hpp"
#include "options.hpp"
#include "pide/gains/gains.hpp"
#include "pide/project_version.hpp"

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
    if (options.c_header_path) outputs.push_back({"--c-header", *options.c_header_path});
    if (options.c_source_path) outputs.push_back({"--c-source", *options.c_source_path});
    if (options.csv_directory)
        for (const std::string& name : gains::csv_file_names())
            outputs.push_back({"--csv", std::filesystem::path(*options.csv_directory) / name});
    return outputs;
}

/// What identifies a file: its device and inode when it exists (hard links
/// and symbolic links resolve to the same), and its absolute normalized path.
struct FileId {
    std::optional<std::pair<dev_t, ino_t>> node;
    std::optional<std::filesystem::path> canonical;

    explicit FileId(const std::filesystem::path& path) {
        struct stat info {};
        if (::stat(path.c_str(), &info) == 0) node = std::make_pair(info.st_dev, info.st_ino);
        std::error_code error;
        auto absolute = std::filesystem::weakly_canonical(std::filesystem::absolute(path, error), error);
        if (!error) canonical = std::move(absolute);
    }
};

/// Whether a and b name the same file: the same existing file, or the same
/// path once made absolute and normalized.
bool same_file(const FileId& a, const FileId& b) {
    if (a.node && b.node && *a.node == *b.node) return true;
    return a.canonical && b.canonical && *a.canonical == *b.canonical;
}

/// What an existing path that is not a regular file is, for messages ("a
/// FIFO (named pipe)"); empty for a regular file or a path that does not exist.
/// Symbolic links are followed: a link to /dev/null is a character device.
std::string special_file_kind(const std::filesystem::path& path) {
    std::error_code error;
    switch (std::filesystem::status(path, error).type()) {
    case std::filesystem::file_type::regular:
    case std::filesystem::file_type::not_found:
    case std::filesystem::file_type::none: return {};
    case std::filesystem::file_type::directory: return "a directory";
    case std::filesystem::file_type::fifo: return "a FIFO (named pipe)";
    case std::filesystem::file_type::character: return "a character device";
    case std::filesystem::file_type::block: return "a block device";
    case std::filesystem::file_type::socket: return "a socket";
    default: return error ? std::string{} : "a special file";
    }
}

/// The first output that exists and is not a regular file (replacing it
/// would replace the node, e.g. /dev/null), or a --csv directory that exists
/// as something else, as a message; empty when there is none.
std::string output_kind_problem(const cli::Options& options, const std::vector<Output>& outputs) {
    if (options.csv_directory) {
        std::error_code error;
        const std::filesystem::path directory(*options.csv_directory);
        if (std::filesystem::exists(directory, error) && !std::filesystem::is_directory(directory, error))
            return "option '--csv': '" + *options.csv_directory + "' exists and is not a directory";
    }
    for (const Output& output : outputs)
        if (const std::string dangling = gains::dangling_link_problem(output.path.parent_path()); !dangling.empty())
            return "option '" + output.option + "': cannot write '" + output.path.string() + "': " + dangling;
    for (const Output& output : outputs)
        if (const std::string kind = special_file_kind(output.path); !kind.empty())
            return "option '" + output.option + "': output '" + output.path.string() + "' exists and is " + kind +
                   ", not a regular file; refusing to replace it";
    return {};
}

/// The first collision of an output with an input (the configuration and
/// the table files it names) or with another output, as a message; empty
/// when there is none.
std::string output_collision(const cli::Options& options, const std::vector<Output>& outputs,
                             const std::vector<std::filesystem::path>& tables) {
    struct Input {
        std::string what;
        std::filesystem::path path;
        FileId id;
    };
    std::vector<Input> inputs;
    inputs.push_back({"the configuration", options.config_path, FileId(options.config_path)});
    for (const auto& table : tables) inputs.push_back({"a table file the configuration names", table, FileId(table)});
    std::vector<FileId> ids;
    for (const Output& output : outputs) ids.emplace_back(output.path);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const Output& output = outputs[i];
        const std::string named = "option '" + output.option + "': output '" + output.path.string() + "'";
        for (const Input& input : inputs)
            if (same_file(ids[i], input.id))
                return named + " is " + input.what + " ('" + input.path.string() + "'); refusing to overwrite an input";
        for (std::size_t j = 0; j < i; ++j)
            if (same_file(ids[i], ids[j]))
                return named + " is also the output of option '" + outputs[j].option + "' ('" +
                       outputs[j].path.string() + "')";
    }
    return {};
}

std::filesystem::path journal_path(const cli::Options& options) {
    std::filesystem::path journal = options.header_path;
    journal += ".journal";
    return journal;
}

bool is_plain_file(const std::filesystem::path& path) {
    std::error_code ignored;
    return std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ignored));
}

/// Replaces or removes outputs as one journaled commit, under the lock of the journal's folder.
void commit_outputs(const cli::Options& options, const gains::CommitPlan& plan) {
    if (plan.removals.empty() && plan.renames.empty()) return;
    // The journal's folder, also for a commit of removals elsewhere (a report beside no header).
    gains::create_output_directories(journal_path(options).parent_path(), journal_path(options));
    const gains::DirectoryLock lock(journal_path(options).parent_path());
    gains::commit_with_journal(journal_path(options), plan);
}

/// Finishes the commit a killed run left and removes the scratch files of these outputs
/// that killed runs left; returns a line for each thing done.
std::vector<std::string> recover_outputs(const cli::Options& options, const std::vector<Output>& outputs) {
    std::vector<std::string> notes;
    const std::filesystem::path journal = journal_path(options);
    std::map<std::filesystem::path, std::vector<std::string>> prefixes;
    prefixes[journal.parent_path()].push_back(journal.filename().string() + ".tmp-");
    for (const Output& output : outputs)
        prefixes[output.path.parent_path()].push_back(output.path.filename().string() + ".tmp-");
    std::error_code error;
    std::optional<gains::DirectoryLock> lock;
    if (std::filesystem::is_directory(journal.parent_path().empty() ? "." : journal.parent_path(), error))
        lock.emplace(journal.parent_path());
    if (auto completed = gains::complete_interrupted_commit(journal)) notes.push_back(std::move(*completed));
    for (const auto& [dir, names] : prefixes) {
        const std::vector<std::string> removed = gains::remove_abandoned_scratch(dir, names);
        for (const std::string& name : removed)
            notes.push_back("removed the scratch file '" + (dir / name).string() + "' of a killed run");
    }
    return notes;
}

void remove_outputs(const cli::Options& options, const std::vector<Output>& outputs) {
    gains::CommitPlan plan;
    for (auto it = outputs.rbegin(); it != outputs.rend(); ++it)  // the header (first) last
        if (is_plain_file(it->path)) plan.removals.push_back(it->path);
    try {
        commit_outputs(options, plan);
    } catch (const gains::OutputError&) {
        // The error being reported is the run's; a removal that failed leaves that file.
    }
}

int fail(std::ostream& err, const cli::Options& options, const std::vector<Output>& outputs, const std::string& message,
         int exit_code) {
    remove_outputs(options, outputs);
    err << "gains_gen: error: " << message << '\n';
    return exit_code;
}

/// The CSV files of an earlier set that this set does not write (the other feedback's).
std::vector<std::filesystem::path> stale_csv_files(const cli::Options& options,
                                                   const std::vector<std::pair<std::string, std::string>>& written) {
    std::vector<std::filesystem::path> stale;
    if (!options.csv_directory) return stale;
    for (const std::string& name : gains::csv_file_names()) {
        bool kept = false;
        for (const auto& file : written) kept = kept || file.first == name;
        const std::filesystem::path path = std::filesystem::path(*options.csv_directory) / name;
        if (!kept && is_plain_file(path)) stale.push_back(path);
    }
    return stale;
}

/// Writes every file as a scratch file (the header last), then commits them.
void write_outputs(const cli::Options& options, const std::vector<std::pair<std::filesystem::path, std::string>>& files,
                   std::vector<std::filesystem::path> stale) {
    gains::CommitPlan plan;
    plan.removals = std::move(stale);
    try {
        for (const auto& [path, text] : files) plan.renames.push_back({gains::write_scratch_file(path, text), path});
    } catch (const gains::OutputError&) {
        for (const gains::FileRename& rename : plan.renames) {
            std::error_code ignored;
            std::filesystem::remove(rename.scratch, ignored);
            gains::release_scratch(rename.scratch);
        }
        throw;
    }
    commit_outputs(options, plan);
}

int repair(const cli::Options& options, const std::vector<Output>& outputs, std::ostream& out, std::ostream& err) {
    std::vector<std::string> notes;
    try {
        notes = recover_outputs(options, outputs);
    } catch (const gains::OutputError& error) {
        err << "gains_gen: error: " << error.what() << '\n';
        return cli::kExitUsage;
    }
    for (const std::string& note : notes) out << "gains_gen: repaired: " << note << '\n';
    if (notes.empty()) out << "gains_gen: nothing to repair for " << options.header_path << '\n';
    return cli::kExitOk;
}

int run_options(const cli::Options& options, std::ostream& out, std::ostream& err) {
    const auto outputs = requested_outputs(options);
    if (const std::string problem = output_kind_problem(options, outputs); !problem.empty()) {
        err << "gains_gen: error: " << problem << '\n';
        return cli::kExitUsage;
    }
    if (options.repair) return repair(options, outputs, out, err);
    try {
        for (const std::string& note : recover_outputs(options, outputs))
            out << "gains_gen: recovered: " << note << '\n';
    } catch (const gains::OutputError& error) {
        err << "gains_gen: error: " << error.what() << '\n';
        return cli::kExitUsage;
    }
    // The configuration is read once: the guard and the parser see the same bytes.
    std::string text;
    std::optional<std::string> read_error;
    try {
        text = gains::read_config_file(options.config_path);
    } catch (const gains::ConfigError& error) {
        read_error = error.what();
    }
    const auto tables =
        read_error ? std::vector<std::filesystem::path>{} : gains::named_table_files(text, options.config_path);
    if (const std::string collision = output_collision(options, outputs, tables); !collision.empty()) {
        err << "gains_gen: error: " << collision << '\n';
        return cli::kExitUsage;
    }
    if (read_error) return fail(err, options, outputs, *read_error, cli::kExitUsage);
    gains::Config config;
    try {
        config = gains::parse_config(text, options.config_path);
        gains::check_table_budget(config);
    } catch (const gains::ConfigError& error) {
        return fail(err, options, outputs, error.what(), cli::kExitUsage);
    }
    if (options.c_header_path)
        if (const std::string problem = cli::c_api_problem(options, config); !problem.empty())
            return fail(err, options, outputs, problem, cli::kExitUsage);
    std::vector<std::pair<std::filesystem::path, std::string>> files;  // the header last
    std::vector<std::filesystem::path> stale;
    std::string summary;
    try {
        const gains::Generated generated = gains::generate(config, options.csv_directory.has_value());
        if (options.csv_directory) {
            auto csv = gains::csv_files(generated);
            stale = stale_csv_files(options, csv);
            for (auto& [name, text] : csv)
                files.emplace_back(std::filesystem::path(*options.csv_directory) / name, std::move(text));
        }
        if (options.report_path) files.emplace_back(*options.report_path, gains::report_json(generated));
        if (options.c_header_path)
            for (auto& file : cli::c_api_outputs(options, generated)) files.push_back(std::move(file));
        files.emplace_back(options.header_path, gains::header_text(generated));
        summary = gains::generation_summary(generated);
    } catch (const gains::NumericalError& error) {
        return fail(err, options, outputs, error.what(), cli::kExitNumerical);
    } catch (const gains::ConfigError& error) {
        return fail(err, options, outputs, error.what(), cli::kExitUsage);
    } catch (const std::exception& error) {
        return fail(err, options, outputs, options.config_path + ": numerical failure: " + error.what(),
                    cli::kExitNumerical);
    }
    try {
        write_outputs(options, files, std::move(stale));
    } catch (const gains::IncompleteCommit& error) {
        err << "gains_gen: error: " << error.what() << '\n';  // the journal finishes it: nothing is removed
        return cli::kExitUsage;
    } catch (const gains::OutputError& error) {
        return fail(err, options, outputs, error.what(), cli::kExitUsage);
    }
    out << "gains_gen: wrote " << options.header_path << " (" << summary << ")\n";
    return cli::kExitOk;
}

}  // namespace

namespace pide::gains_cli {

int run(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
    Options options;
    try {
        options = parse_options(arguments);
    } catch (const UsageError& error) {
        err << "gains_gen: error: " << error.what() << '\n' << usage_text();
        return kExitUsage;
    }
    if (options.help) {
        out << usage_text();
        return kExitOk;
    }
    if (options.version) {
        out << "gains_gen " << pide::kProjectVersion << '\n';
        return kExitOk;
    }
    return run_options(options, out, err);
}

}  // namespace pide::gains_cli
