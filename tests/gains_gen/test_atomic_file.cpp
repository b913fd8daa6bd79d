// Output files: whole or absent, never a temporary left behind.
#include "pide/gains/atomic_file.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::size_t entries(const fs::path& directory) {
    std::size_t count = 0;
    for ([[maybe_unused]] const auto& entry : fs::recursive_directory_iterator(directory)) ++count;
    return count;
}

/// A scratch name no other test process uses at the same time: name + random token + counter.
std::string unique_name(const std::string& name) {
    static const unsigned long long token =
        (static_cast<unsigned long long>(std::random_device{}()) << 32) ^ std::random_device{}();
    static std::atomic<unsigned> counter{0};
    return name + "_" + std::to_string(token) + "_" + std::to_string(counter++);
}

struct ScratchDirectory {
    fs::path path;
    explicit ScratchDirectory(const char* name) : path(fs::temp_directory_path() / unique_name(name)) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~ScratchDirectory() { fs::remove_all(path); }
};

}  // namespace

TEST_CASE("atomic file: writes, replaces and creates directories") {
    ScratchDirectory scratch("pide_gains_atomic_write");
    const fs::path file = scratch.path / "sub" / "dir" / "out.hpp";
    pide::gains::write_file_atomic(file, "first version, rather long\n");
    CHECK(read(file) == "first version, rather long\n");
    pide::gains::write_file_atomic(file, std::string("short\0binary", 12));
    CHECK(read(file) == std::string("short\0binary", 12));
    CHECK(entries(scratch.path) == 3);  // sub, sub/dir, out.hpp: no temporary left
}

TEST_CASE("atomic file: an unwritable place throws and leaves nothing") {
    ScratchDirectory scratch("pide_gains_atomic_unwritable");
    std::ofstream(scratch.path / "blocker") << "a regular file";
    std::string message;
    try {
        pide::gains::write_file_atomic(scratch.path / "blocker" / "out.hpp", "text");
    } catch (const pide::gains::OutputError& error) {
        message = error.what();
    }
    CHECK(message.find("cannot write '" + (scratch.path / "blocker" / "out.hpp").string() + "': ") == 0);
    CHECK(entries(scratch.path) == 1);
    // the target is an existing directory: the rename fails, the temporary is removed
    fs::create_directories(scratch.path / "taken");
    std::ofstream(scratch.path / "taken" / "inside") << "x";
    CHECK_THROWS_AS(pide::gains::write_file_atomic(scratch.path / "taken", "text"), pide::gains::OutputError);
    CHECK(entries(scratch.path) == 3);
    CHECK(read(scratch.path / "taken" / "inside") == "x");
}
