#include "pide/gains/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

namespace pide::gains {

namespace {

std::atomic<unsigned long> temporary_counter{0};

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& reason) {
    throw OutputError("cannot write '" + path.string() + "': " + reason);
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view contents) {
    std::error_code error;
    const std::filesystem::path parent = path.parent_path();
    if (!parent.empty()) {
        std::filesystem::create_directories(parent, error);
        if (error) fail(path, error.message());
    }
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temporary_counter++);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) fail(path, std::strerror(errno));
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
        out.flush();
        if (!out) {
            const std::string reason = std::strerror(errno);
            out.close();
            std::filesystem::remove(temporary, error);
            fail(path, reason);
        }
    }
    std::filesystem::rename(temporary, path, error);
    if (error) {
        const std::string reason = error.message();
        std::filesystem::remove(temporary, error);
        fail(path, reason);
    }
}

}  // namespace pide::gains
