// gains_gen's inputs and outputs: the guard that keeps outputs off the inputs
// (also after a byte order mark), outputs that are not regular files, and
// inputs that are not regular files or are too large.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "cli_run.hpp"

namespace {

using namespace pide_test;

const std::string kBom = "\xEF\xBB\xBF";

bool is_fifo(const std::string& path) {
    struct stat info {};
    return ::lstat(path.c_str(), &info) == 0 && S_ISFIFO(info.st_mode);
}

/// Opens the FIFO for writing and closes it again whenever a reader has it
/// open, until stopped: a reader that blocks on it sees the end of the file
/// instead of hanging the test.
class FifoUnblocker {
public:
    explicit FifoUnblocker(std::string path) : path_(std::move(path)), thread_([this] { loop(); }) {}
    ~FifoUnblocker() {
        stop_ = true;
        thread_.join();
    }
    FifoUnblocker(const FifoUnblocker&) = delete;
    FifoUnblocker& operator=(const FifoUnblocker&) = delete;

private:
    void loop() {
        while (!stop_) {
            const int fd = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
            if (fd >= 0) ::close(fd);
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    std::string path_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

/// Writes `text` into the FIFO once a reader has opened it (until stopped).
class FifoWriter {
public:
    FifoWriter(std::string path, std::string text)
        : path_(std::move(path)), text_(std::move(text)), thread_([this] { loop(); }) {}
    ~FifoWriter() {
        stop_ = true;
        thread_.join();
    }
    FifoWriter(const FifoWriter&) = delete;
    FifoWriter& operator=(const FifoWriter&) = delete;

private:
    void loop() {
        while (!stop_) {
            const int fd = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
            if (fd >= 0) {
                const ssize_t written = ::write(fd, text_.data(), text_.size());
                ::close(fd);
                if (written == static_cast<ssize_t>(text_.size())) return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    std::string path_, text_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace

TEST_CASE("gains_gen inputs: a byte order mark does not hide a table from the output guard") {
    Scratch scratch("pide_gains_bom_guard");
    write_bytes(scratch / "c.csv", kCTable);
    write_bytes(scratch / "it.conf", kBom + "c_table = c.csv\n" + kQuickPlant);
    const CliRun run = run_gains_gen({"--config", scratch / "it.conf", "--out", scratch / "c.csv"});
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err,
                   "option '--out': output '" + scratch / "c.csv" + "' is a table file the configuration names"));
    CHECK(read_bytes(scratch / "c.csv") == kCTable);
    CHECK(entries(scratch.path) == std::set<std::string>{"c.csv", "it.conf"});
}

TEST_CASE("gains_gen inputs: ... nor when the configuration also has an error") {
    Scratch scratch("pide_gains_bom_guard_error");
    write_bytes(scratch / "c.csv", kCTable);
    std::string broken = kBom + "c_table = c.csv\n" + kQuickPlant;
    broken.erase(broken.find("D1 = 1\n"), 7);
    write_bytes(scratch / "it.conf", broken);
    const CliRun run = run_gains_gen({"--config", scratch / "it.conf", "--out", scratch / "c.csv"});
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err, "is a table file the configuration names"));
    CHECK(read_bytes(scratch / "c.csv") == kCTable);
    // f_table on the first line, a report on it.
    write_bytes(scratch / "f.conf", kBom + "f_table = c.csv\nc = 0\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\n");
    const CliRun report =
        run_gains_gen({"--config", scratch / "f.conf", "--out", scratch / "out.hpp", "--report", scratch / "c.csv"});
    CHECK(report.exit_code == 2);
    CHECK(contains(report.err, "option '--report': output '" + scratch / "c.csv" + "' is a table file"));
    CHECK(read_bytes(scratch / "c.csv") == kCTable);
    CHECK(entries(scratch.path) == std::set<std::string>{"c.csv", "it.conf", "f.conf"});
}

TEST_CASE("gains_gen outputs: a FIFO as --out, --report or a --csv file is refused and left alone") {
    Scratch scratch("pide_gains_fifo_out");
    write_bytes(scratch / "ok.conf", "c = 0\n" + kQuickPlant);
    REQUIRE(::mkfifo((scratch / "pipe").c_str(), 0600) == 0);
    const CliRun out = run_gains_gen({"--config", scratch / "ok.conf", "--out", scratch / "pipe"});
    CHECK(out.exit_code == 2);
    CHECK(contains(out.err, "option '--out': output '" + scratch / "pipe" +
                                "' exists and is a FIFO (named pipe), not a regular file; refusing to replace it"));
    CHECK(is_fifo(scratch / "pipe"));
    const CliRun report =
        run_gains_gen({"--config", scratch / "ok.conf", "--out", scratch / "a.hpp", "--report", scratch / "pipe"});
    CHECK(report.exit_code == 2);
    CHECK(contains(report.err, "option '--report': output '" + scratch / "pipe" + "' exists and is a FIFO"));
    CHECK(is_fifo(scratch / "pipe"));
    fs::create_directories(scratch.path / "csv");
    REQUIRE(::mkfifo((scratch / "csv/K.csv").c_str(), 0600) == 0);
    const CliRun csv =
        run_gains_gen({"--config", scratch / "ok.conf", "--out", scratch / "a.hpp", "--csv", scratch / "csv"});
    CHECK(csv.exit_code == 2);
    CHECK(contains(csv.err, "option '--csv': output '" + scratch / "csv/K.csv" + "' exists and is a FIFO"));
    CHECK(is_fifo(scratch / "csv/K.csv"));
    CHECK(entries(scratch.path) == std::set<std::string>{"ok.conf", "pipe", "csv", "csv/K.csv"});
}

TEST_CASE("gains_gen outputs: a device node is refused and left alone (a link to /dev/null, mknod when allowed)") {
    Scratch scratch("pide_gains_device_out");
    write_bytes(scratch / "ok.conf", "c = 0\n" + kQuickPlant);
    // The link is replaced, not /dev/null, if the guard fails: safe to test anywhere.
    fs::create_symlink("/dev/null", scratch.path / "null_link");
    const CliRun link = run_gains_gen({"--config", scratch / "ok.conf", "--out", scratch / "null_link"});
    CHECK(link.exit_code == 2);
    CHECK(contains(link.err, "option '--out': output '" + scratch / "null_link" +
                                 "' exists and is a character device, not a regular file; refusing to replace it"));
    CHECK(fs::is_symlink(scratch.path / "null_link"));
    CHECK(fs::read_symlink(scratch.path / "null_link") == "/dev/null");
    CHECK(fs::is_character_file("/dev/null"));
    // A node of its own (the device of /dev/null) needs privileges: skipped without them.
    if (::mknod((scratch / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
        MESSAGE("mknod is not permitted here: the device-node case is skipped");
    } else {
        const CliRun node =
            run_gains_gen({"--config", scratch / "ok.conf", "--out", scratch / "a.hpp", "--report", scratch / "null"});
        CHECK(node.exit_code == 2);
        CHECK(contains(node.err,
                       "option '--report': output '" + scratch / "null" + "' exists and is a character device"));
        CHECK(fs::is_character_file(scratch.path / "null"));
    }
    std::set<std::string> expected{"ok.conf", "null_link"};
    if (fs::exists(fs::symlink_status(scratch.path / "null"))) expected.insert("null");
    CAPTURE(listed(entries(scratch.path)));
    CHECK(entries(scratch.path) == expected);
}

TEST_CASE("gains_gen outputs: a directory as --out is refused before anything is written") {
    Scratch scratch("pide_gains_directory_out");
    write_bytes(scratch / "ok.conf", "c = 0\n" + kQuickPlant);
    fs::create_directories(scratch.path / "dir");
    const CliRun run =
        run_gains_gen({"--config", scratch / "ok.conf", "--out", scratch / "dir", "--report", scratch / "r.json"});
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err,
                   "option '--out': output '" + scratch / "dir" + "' exists and is a directory, not a regular file"));
    CHECK(entries(scratch.path) == std::set<std::string>{"ok.conf", "dir"});
    // --csv names a directory; one that exists as a file is refused as well.
    write_bytes(scratch / "file", "a file\n");
    const CliRun csv =
        run_gains_gen({"--config", scratch / "ok.conf", "--out", scratch / "a.hpp", "--csv", scratch / "file"});
    CHECK(csv.exit_code == 2);
    CHECK(contains(csv.err, "option '--csv': '" + scratch / "file" + "' exists and is not a directory"));
    CHECK(entries(scratch.path) == std::set<std::string>{"ok.conf", "dir", "file"});
}

TEST_CASE("gains_gen inputs: a FIFO named as c_table or f_table is refused without blocking") {
    Scratch scratch("pide_gains_fifo_table");
    REQUIRE(::mkfifo((scratch / "c.fifo").c_str(), 0600) == 0);
    write_bytes(scratch / "it.conf", "c_table = c.fifo\n" + kQuickPlant);
    FifoUnblocker unblock(scratch / "c.fifo");
    const CliRun run = run_gains_gen({"--config", scratch / "it.conf", "--out", scratch / "a.hpp"});
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err, "it.conf:1: key 'c_table': value 'c.fifo': unreadable table file: cannot read '" +
                                scratch / "c.fifo" + "': it is a FIFO (named pipe), not a regular file"));
    write_bytes(scratch / "f.conf", "c = 0\nf_table = c.fifo\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\n");
    const CliRun f = run_gains_gen({"--config", scratch / "f.conf", "--out", scratch / "a.hpp"});
    CHECK(f.exit_code == 2);
    CHECK(contains(f.err, "f.conf:2: key 'f_table': value 'c.fifo': unreadable table file"));
    CHECK(contains(f.err, "it is a FIFO (named pipe), not a regular file"));
    CHECK(is_fifo(scratch / "c.fifo"));
    CHECK(entries(scratch.path) == std::set<std::string>{"c.fifo", "it.conf", "f.conf"});
}

TEST_CASE("gains_gen inputs: a device named as a table is refused (/dev/null)") {
    Scratch scratch("pide_gains_device_table");
    write_bytes(scratch / "it.conf", "c_table = /dev/null\n" + kQuickPlant);
    const CliRun run = run_gains_gen({"--config", scratch / "it.conf", "--out", scratch / "a.hpp"});
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err,
                   "key 'c_table': value '/dev/null': unreadable table file: cannot read '/dev/null': it is a "
                   "character device, not a regular file"));
    CHECK(entries(scratch.path) == std::set<std::string>{"it.conf"});
}

TEST_CASE("gains_gen inputs: an endless device named as a table is refused (/dev/zero)") {
    Scratch scratch("pide_gains_zero_table");
    write_bytes(scratch / "it.conf", "c = 0\nf_table = /dev/zero\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\n");
    const CliRun run = run_gains_gen({"--config", scratch / "it.conf", "--out", scratch / "a.hpp"});
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err,
                   "key 'f_table': value '/dev/zero': unreadable table file: cannot read '/dev/zero': it is a "
                   "character device, not a regular file"));
}

TEST_CASE("gains_gen inputs: tables and configurations larger than 64 MiB are refused, naming the limit") {
    Scratch scratch("pide_gains_large_input");
    {
        std::ofstream big(scratch / "big.csv", std::ios::binary);
        big << kCTable;
    }
    fs::resize_file(scratch.path / "big.csv", (std::uintmax_t{64} << 20) + 1);  // sparse: no disk used
    write_bytes(scratch / "it.conf", "c_table = big.csv\n" + kQuickPlant);
    const CliRun run = run_gains_gen({"--config", scratch / "it.conf", "--out", scratch / "a.hpp"});
    CHECK(run.exit_code == 2);
    CHECK(contains(run.err, "it.conf:1: key 'c_table': value 'big.csv': unreadable table file: cannot read '" +
                                scratch / "big.csv" +
                                "': it is larger than 64 MiB (67108864 bytes), the limit of "
                                "configuration and table files"));
    fs::copy_file(scratch.path / "big.csv", scratch.path / "big.conf");
    const CliRun config = run_gains_gen({"--config", scratch / "big.conf", "--out", scratch / "a.hpp"});
    CHECK(config.exit_code == 2);
    CHECK(contains(config.err, "big.conf: cannot read '" + scratch / "big.conf" + "': it is larger than 64 MiB"));
    // Exactly 64 MiB is read (and fails as a table, not as a file).
    fs::resize_file(scratch.path / "big.csv", std::uintmax_t{64} << 20);
    const CliRun limit = run_gains_gen({"--config", scratch / "it.conf", "--out", scratch / "a.hpp"});
    CHECK(limit.exit_code == 2);
    CHECK_FALSE(contains(limit.err, "larger than"));
    CHECK(entries(scratch.path) == std::set<std::string>{"it.conf", "big.csv", "big.conf"});
}

TEST_CASE("gains_gen inputs: the configuration is read once, so it may come from a pipe") {
    Scratch scratch("pide_gains_config_pipe");
    REQUIRE(::mkfifo((scratch / "plant.conf").c_str(), 0600) == 0);
    const FifoWriter writer(scratch / "plant.conf", "c = 0\n" + kQuickPlant);
    const CliRun run = run_gains_gen({"--config", scratch / "plant.conf", "--out", scratch / "a.hpp"});
    CHECK(run.exit_code == 0);
    CHECK(run.err.empty());
    CHECK(contains(read_bytes(scratch.path / "a.hpp"), "struct Gains"));
}
