// In-process runs of the gains_gen command (pide/gains_cli/app.hpp) in
// scratch directories, for the tests of its inputs, outputs and messages.
#pragma once

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pide/gains_cli/app.hpp"

namespace pide_test {

namespace fs = std::filesystem;

/// A fresh directory under the temporary directory, removed at the end.
struct Scratch {
    fs::path path;
    explicit Scratch(const std::string& name) {
        static const unsigned long long token =
            (static_cast<unsigned long long>(std::random_device{}()) << 32) ^ std::random_device{}();
        static std::atomic<unsigned> counter{0};
        path = fs::temp_directory_path() / (name + "_" + std::to_string(token) + "_" + std::to_string(counter++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Scratch() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;

    std::string operator/(const std::string& name) const { return (path / name).string(); }
};

inline std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return std::move(text).str();
}

inline void write_bytes(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
}

/// The names of the entries of a directory (recursively, relative to it).
inline std::set<std::string> entries(const fs::path& directory) {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(directory))
        names.insert(entry.path().lexically_relative(directory).string());
    return names;
}

/// The names of a set, for CAPTURE.
inline std::string listed(const std::set<std::string>& names) {
    std::string text;
    for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
    return "{" + text + "}";
}

struct CliRun {
    int exit_code = -1;
    std::string out, err;
};

inline CliRun run_gains_gen(const std::vector<std::string>& arguments) {
    std::ostringstream out, err;
    CliRun run;
    run.exit_code = pide::gains_cli::run(arguments, out, err);
    run.out = std::move(out).str();
    run.err = std::move(err).str();
    return run;
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// A valid configuration (the solve takes milliseconds).
inline const std::string kQuickPlant =
    "f = 0\n"
    "D1 = 1\n"
    "D2 = 2\n"
    "period = 0.1\n"
    "sensors = 11\n"
    "grid = 8\n";

/// A c table: c(x) = x (1 - x) at 11 knots.
inline const std::string kCTable =
    "x,c\n0,0\n0.1,0.09\n0.2,0.16\n0.3,0.21\n0.4,0.24\n0.5,0.25\n0.6,0.24\n0.7,0.21\n0.8,0.16\n0.9,0.09\n1,0\n";

}  // namespace pide_test
