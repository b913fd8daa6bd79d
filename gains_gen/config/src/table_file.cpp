#include "pide/gains/table_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "text.hpp"

namespace pide::gains {

namespace {

using text::trim;

constexpr std::size_t kMinKnots = 4;
constexpr double kCoverTolerance = 1e-9;

struct Row {
    std::size_t line;
    std::vector<std::string_view> fields;
};

std::vector<Row> split_rows(std::string_view contents) {
    std::vector<Row> rows;
    text::Lines lines(contents);
    std::string_view content;
    std::size_t line = 0;
    while (lines.next(content, line)) {
        const std::string_view text = trim(content);
        if (text.empty() || text.front() == '#') continue;
        Row row{line, {}};
        std::string_view rest = text;
        for (;;) {
            const std::size_t comma = rest.find(',');
            row.fields.push_back(trim(rest.substr(0, comma)));
            if (comma == std::string_view::npos) break;
            rest.remove_prefix(comma + 1);
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

/// Closes a file descriptor at the end of its scope.
struct Descriptor {
    int fd;
    ~Descriptor() { ::close(fd); }
};

std::string file_type_name(mode_t mode) {
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "a special file";
}

[[noreturn]] void fail(std::string_view source, std::size_t line, const std::string& what) {
    throw TableError(std::string(source) + ":" + std::to_string(line) + ": " + what);
}

/// Whether a cell is meant as a number: starts like one, or from_chars reads
/// a number from its start (so "nan", "inf", "infinity" count).
bool looks_numeric(std::string_view field) {
    if (field.empty()) return false;
    if (std::isdigit(static_cast<unsigned char>(field.front())) || field.front() == '.' || field.front() == '-' ||
        field.front() == '+')
        return true;
    double value = 0.0;
    return std::from_chars(field.data(), field.data() + field.size(), value).ptr != field.data();
}

/// A first row is a header (column names) only when none of its cells looks like a number.
bool is_header(const Row& row) {
    for (const std::string_view field : row.fields)
        if (looks_numeric(field)) return false;
    return true;
}

double parse_number(std::string_view source, const Row& row, std::size_t column) {
    std::string_view field = row.fields[column];
    std::string_view digits = field;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [last, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const bool whole = !digits.empty() && last == digits.data() + digits.size();
    const std::string where = "column " + std::to_string(column + 1) + ": ";
    if (whole && error == std::errc::result_out_of_range)
        fail(source, row.line, where + text::quoted(field) + " is " + text::range_problem(digits));
    if (whole && error == std::errc() && !std::isfinite(value))
        fail(source, row.line, where + text::quoted(field) + " is not a finite number");
    if (!whole || error != std::errc()) fail(source, row.line, where + "malformed number " + text::quoted(field));
    return value;
}

void check_knots(std::string_view source, std::size_t line, const std::vector<double>& knots, std::string_view what) {
    if (knots.size() < kMinKnots)
        fail(source, line,
             std::string(what) + ": " + std::to_string(knots.size()) + " knots, at least " + std::to_string(kMinKnots) +
                 " are needed");
    for (std::size_t i = 1; i < knots.size(); ++i)
        if (!(knots[i] > knots[i - 1]))
            fail(source, line, std::string(what) + " must be strictly increasing (knot " + std::to_string(i + 1) + ")");
    if (knots.front() > kCoverTolerance || knots.back() < 1.0 - kCoverTolerance)
        fail(source, line, std::string(what) + " must cover [0, 1]");
}

}  // namespace

std::string read_text_file(const std::filesystem::path& path, FileKind kind) {
    const std::string name = path.string();
    const auto failure = [&name](const std::string& reason) {
        return TableError("cannot read '" + name + "': " + reason);
    };
    // O_NONBLOCK: opening a FIFO does not wait for a writer, so it can be refused.
    const int fd = ::open(name.c_str(), O_RDONLY | O_CLOEXEC | (kind == FileKind::regular ? O_NONBLOCK : 0));
    if (fd < 0) throw failure(std::strerror(errno));
    const Descriptor closer{fd};
    struct stat info {};
    if (::fstat(fd, &info) != 0) throw failure(std::strerror(errno));
    if (S_ISDIR(info.st_mode)) throw failure("it is a directory, not a file");
    if (kind == FileKind::regular && !S_ISREG(info.st_mode))
        throw failure("it is " + file_type_name(info.st_mode) + ", not a regular file");
    const std::string too_large = "it is larger than " + std::to_string(kMaxInputFileBytes >> 20) + " MiB (" +
                                  std::to_string(kMaxInputFileBytes) +
                                  " bytes), the limit of configuration and table files";
    if (S_ISREG(info.st_mode) && static_cast<std::uintmax_t>(info.st_size) > kMaxInputFileBytes)
        throw failure(too_large);
    std::string bytes;
    char buffer[65536];
    for (;;) {
        const ssize_t count = ::read(fd, buffer, sizeof buffer);
        if (count < 0 && errno == EINTR) continue;
        if (count < 0) throw failure(std::strerror(errno));
        if (count == 0) break;
        if (bytes.size() + static_cast<std::size_t>(count) > kMaxInputFileBytes) throw failure(too_large);
        bytes.append(buffer, static_cast<std::size_t>(count));
    }
    return bytes;
}

CubicSpline parse_c_table(std::string_view contents, std::string_view source_name) {
    std::vector<Row> rows = split_rows(contents);
    std::size_t first = 0;
    if (!rows.empty() && is_header(rows[0])) first = 1;
    std::vector<double> knots, values;
    for (std::size_t r = first; r < rows.size(); ++r) {
        if (rows[r].fields.size() != 2)
            fail(source_name, rows[r].line, "expected 2 fields 'x,c', found " + std::to_string(rows[r].fields.size()));
        knots.push_back(parse_number(source_name, rows[r], 0));
        values.push_back(parse_number(source_name, rows[r], 1));
    }
    check_knots(source_name, rows.empty() ? 1 : rows.back().line, knots, "x knots");
    return CubicSpline(std::move(knots), std::move(values));
}

BicubicSpline parse_f_table(std::string_view contents, std::string_view source_name) {
    std::vector<Row> rows = split_rows(contents);
    if (rows.empty()) fail(source_name, 1, "empty table: the first row must hold the y knots");
    const Row& header = rows[0];
    std::vector<double> y_knots;
    for (std::size_t c = 1; c < header.fields.size(); ++c) y_knots.push_back(parse_number(source_name, header, c));
    check_knots(source_name, header.line, y_knots, "y knots (first row)");
    std::vector<double> x_knots, values;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const Row& row = rows[r];
        if (row.fields.size() != y_knots.size() + 1)
            fail(source_name, row.line,
                 "expected " + std::to_string(y_knots.size() + 1) + " fields (x and one value per y knot), found " +
                     std::to_string(row.fields.size()));
        x_knots.push_back(parse_number(source_name, row, 0));
        for (std::size_t c = 1; c < row.fields.size(); ++c) values.push_back(parse_number(source_name, row, c));
    }
    check_knots(source_name, rows.back().line, x_knots, "x knots (first column)");
    return BicubicSpline(std::move(x_knots), std::move(y_knots), values);
}

}  // namespace pide::gains
