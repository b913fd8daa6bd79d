// pide/gains/atomic_file.hpp - output files appear whole or not at all.
//
//     PATH.tmp-<pid>-<n>  written, flushed, closed   then   rename -> PATH
//
// The temporary sits in PATH's directory, so the rename never crosses file
// systems; on any failure it is removed and OutputError names PATH and the
// reason. Missing parent directories are created.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace pide::gains {

class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

}  // namespace pide::gains
