#include "pide/sim/pil_target.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "pide/pil_protocol.hpp"

namespace pide::sim {

namespace {

namespace pil = pide::pil;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kStderrTail = 2000;  // characters of the child's stderr kept for messages
constexpr std::size_t kShownBytes = 32;    // received bytes shown in a message

std::string hex_and_text(const unsigned char* data, std::size_t count) {
    std::string hex, text;
    char byte[4];
    for (std::size_t i = 0; i < count && i < kShownBytes; ++i) {
        std::snprintf(byte, sizeof byte, i == 0 ? "%02x" : " %02x", data[i]);
        hex.append(byte);
        text += data[i] >= 0x20 && data[i] < 0x7f ? static_cast<char>(data[i]) : '.';
    }
    if (count > kShownBytes) hex += " ...";
    std::string out = std::to_string(count);
    out.append(count == 1 ? " byte" : " bytes");
    if (count > 0) out.append(": ").append(hex).append(" ('").append(text).append("')");
    return out;
}

void close_fd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
}

}  // namespace

PilTarget::PilTarget(const PilSettings& settings, const PilExpectation& expected)
    : settings_(settings), config_name_(expected.config_name), sensor_count_(expected.sensor_count) {
    if (settings_.command.empty()) throw PilError("PIL: the target command is empty");
    if (!(settings_.reply_timeout_s > 0.0)) throw PilError("PIL: the reply timeout must be > 0");
    int in[2], out[2], err[2];
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0)
        throw PilError(std::string("PIL: cannot create pipes: ") + std::strerror(errno));
    previous_sigpipe_ = std::signal(SIGPIPE, SIG_IGN);
    pid_ = ::fork();
    if (pid_ < 0) {
        for (int fd : {in[0], in[1], out[0], out[1], err[0], err[1]}) ::close(fd);
        std::signal(SIGPIPE, previous_sigpipe_);
        throw PilError(std::string("PIL: cannot start the target: fork: ") + std::strerror(errno));
    }
    if (pid_ == 0) {
        ::setpgid(0, 0);
        std::signal(SIGPIPE, SIG_DFL);
        ::dup2(in[0], 0);
        ::dup2(out[1], 1);
        ::dup2(err[1], 2);
        ::execl("/bin/sh", "sh", "-c", settings_.command.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::setpgid(pid_, pid_);
    ::close(in[0]);
    ::close(out[1]);
    ::close(err[1]);
    to_child_ = in[1];
    from_child_ = out[0];
    child_stderr_ = err[0];

    unsigned char hello[pil::kHelloBytes];
    read_exact(hello, 1, "the hello frame");
    if (hello[0] != pil::kHello) fail("the first frame is not a hello ('H')", hello, 1);
    read_exact(hello + 1, sizeof hello - 1, "the hello frame");
    const pil::Hello h = pil::decode_hello(hello);
    if (h.version != pil::kProtocolVersion)
        fail("protocol version " + std::to_string(h.version) + ", host_sim speaks " +
                 std::to_string(pil::kProtocolVersion),
             hello, sizeof hello);
    char digests[80];
    std::snprintf(digests, sizeof digests, "0x%016llx, the configuration's 0x%016llx",
                  static_cast<unsigned long long>(h.config_digest),
                  static_cast<unsigned long long>(expected.config_digest));
    if (h.config_digest != expected.config_digest)
        fail("the image was built for another configuration than " + config_name_ + " (its config_digest " + digests +
                 "; build the PIL image from this configuration)",
             nullptr, 0);
    if (h.sensor_count != expected.sensor_count)
        fail("the image reads " + std::to_string(h.sensor_count) + " samples per step, " + config_name_ + " has " +
                 std::to_string(expected.sensor_count),
             hello, sizeof hello);
    if (h.scalar_bytes != 4 && h.scalar_bytes != 8)
        fail("scalar of " + std::to_string(h.scalar_bytes) + " bytes (4 or 8 expected)", hello, sizeof hello);
    if (!std::isfinite(h.ticks_per_instruction) || h.ticks_per_instruction < 0.0)
        fail("ticks per instruction not finite or negative", hello, sizeof hello);
    scalar_bytes_ = h.scalar_bytes;
    ticks_per_instruction_ = h.ticks_per_instruction;
    frame_.resize(pil::samples_bytes(sensor_count_));
}

PilTarget::~PilTarget() {
    if (pid_ > 0 && !exited_) {
        ::kill(-pid_, SIGKILL);
        ::kill(pid_, SIGKILL);
        int status = 0;
        ::waitpid(pid_, &status, 0);
    }
    close_fd(to_child_);
    close_fd(from_child_);
    close_fd(child_stderr_);
    std::signal(SIGPIPE, previous_sigpipe_);
}

void PilTarget::preload(const std::function<double(std::size_t)>& input_at_lag,
                        const std::function<double(std::size_t)>& outlet_at_lag, pide::PastInput past) {
    unsigned char request[pil::kPreloadRequestBytes];
    unsigned char answer[pil::kPreloadAnswerBytes] = {pil::kPreloadAnswer};
    while (true) {
        read_exact(request, 1, "a preload request ('Q') or the ready frame ('R')");
        if (request[0] == pil::kReady) return;
        if (request[0] != pil::kPreloadRequest)
            fail("expected a preload request ('Q') or the ready frame ('R')", request, 1);
        read_exact(request + 1, sizeof request - 1, "a preload request");
        const std::uint32_t lag = pil::get_u32(request + 2);
        const bool past_request = request[1] == pil::kPastInput;
        const bool valid = request[1] == pil::kInputHistory || (request[1] == pil::kOutletHistory && lag >= 1) ||
                           (past_request && lag == 0);
        if (!valid)
            fail("a preload request for history " + std::to_string(request[1]) + " at lag " + std::to_string(lag) +
                     " (history 0 with any lag, 1 with lag >= 1, or 2 with lag 0, expected)",
                 request, sizeof request);
        const double value = past_request                       ? (past == pide::PastInput::continuous ? 1.0 : 0.0)
                             : request[1] == pil::kInputHistory ? input_at_lag(lag)
                                                                : outlet_at_lag(lag);
        pil::put_f64(answer + 1, value);
        write_all(answer, sizeof answer, "a preload answer");
    }
}

double PilTarget::step(const double* samples) {
    frame_[0] = pil::kSamples;
    pil::put_u32(frame_.data() + 1, next_step_);
    for (std::size_t j = 0; j < sensor_count_; ++j) pil::put_f64(frame_.data() + 5 + 8 * j, samples[j]);
    const std::string which = "step " + std::to_string(next_step_);
    write_all(frame_.data(), frame_.size(), "the samples of " + which);
    unsigned char reply[pil::kReplyBytes];
    read_exact(reply, 1, "the reply to " + which);
    if (reply[0] != pil::kReply) fail("the reply to " + which + " is not a 'U' frame", reply, 1);
    read_exact(reply + 1, sizeof reply - 1, "the reply to " + which);
    const pil::Reply r = pil::decode_reply(reply);
    if (r.step != next_step_)
        fail("the reply to " + which + " names step " + std::to_string(r.step), reply, sizeof reply);
    if (!std::isfinite(r.applied)) fail("the reply to " + which + " has a non-finite U", reply, sizeof reply);
    ++next_step_;
    last_applied_ = r.applied;
    last_status_.flags = r.flags;
    last_status_.bad_samples = r.bad_samples;
    instructions_.push_back(r.instructions);
    return last_applied_;
}

void PilTarget::finish() {
    const unsigned char end = pil::kEnd;
    write_all(&end, 1, "the end frame");
    close_fd(to_child_);
    unsigned char extra[kShownBytes];
    const auto deadline = Clock::now() + std::chrono::duration<double>(settings_.reply_timeout_s);
    std::size_t extra_count = 0;
    while (true) {
        pollfd fds{from_child_, POLLIN, 0};
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) fail("the target did not close its output after the end frame", extra, extra_count);
        drain_stderr();
        if (::poll(&fds, 1, static_cast<int>(std::min<long long>(left, 100))) <= 0) continue;
        unsigned char buffer[256];
        const ssize_t got = ::read(from_child_, buffer, sizeof buffer);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) break;
        for (ssize_t i = 0; i < got && extra_count < sizeof extra; ++i) extra[extra_count++] = buffer[i];
    }
    if (extra_count > 0) fail("bytes after the end frame", extra, extra_count);
    while (!exited_) {
        child_state();
        if (exited_) break;
        if (Clock::now() > deadline) fail("the target did not exit after the end frame", nullptr, 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (exit_status_ != 0) fail("the target ended with " + child_state() + " after the end frame", nullptr, 0);
}

void PilTarget::read_exact(unsigned char* data, std::size_t count, const std::string& awaiting) {
    std::size_t have = 0;
    const auto deadline = Clock::now() + std::chrono::duration<double>(settings_.reply_timeout_s);
    while (have < count) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) {
            char seconds[32];
            std::snprintf(seconds, sizeof seconds, "%g", settings_.reply_timeout_s);
            fail(std::string("no frame within ") + seconds + " s (the reply timeout) while awaiting " + awaiting, data,
                 have);
        }
        pollfd fds[2] = {{from_child_, POLLIN, 0}, {child_stderr_, POLLIN, 0}};
        const int ready = ::poll(fds, child_stderr_ >= 0 ? 2 : 1, static_cast<int>(left));
        if (ready < 0 && errno != EINTR) fail(std::string("poll: ") + std::strerror(errno), data, have);
        if (ready <= 0) continue;
        if (fds[1].revents != 0) drain_stderr();
        if (fds[0].revents == 0) continue;
        const ssize_t got = ::read(from_child_, data + have, count - have);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) fail(std::string("read: ") + std::strerror(errno), data, have);
        if (got == 0) fail("the target closed its output while " + awaiting + " was awaited", data, have);
        have += static_cast<std::size_t>(got);
    }
}

void PilTarget::write_all(const unsigned char* data, std::size_t count, const std::string& sending) {
    std::size_t done = 0;
    while (done < count) {
        const ssize_t put = ::write(to_child_, data + done, count - done);
        if (put < 0 && errno == EINTR) continue;
        if (put < 0)
            fail("cannot send " + sending + " (" + std::strerror(errno) +
                     (errno == EPIPE ? ": the target stopped reading its input)" : ")"),
                 nullptr, 0);
        done += static_cast<std::size_t>(put);
    }
}

void PilTarget::drain_stderr() {
    while (child_stderr_ >= 0) {
        pollfd fds{child_stderr_, POLLIN, 0};
        if (::poll(&fds, 1, 0) <= 0) return;
        char buffer[512];
        const ssize_t got = ::read(child_stderr_, buffer, sizeof buffer);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) {
            close_fd(child_stderr_);
            return;
        }
        stderr_tail_.append(buffer, static_cast<std::size_t>(got));
        if (stderr_tail_.size() > kStderrTail) stderr_tail_.erase(0, stderr_tail_.size() - kStderrTail);
    }
}

std::string PilTarget::child_state() {
    if (!exited_ && pid_ > 0) {
        int status = 0;
        const pid_t done = ::waitpid(pid_, &status, WNOHANG);
        if (done == pid_) {
            exited_ = true;
            exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
            ended_as_ = WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                            : "exit status " + std::to_string(exit_status_);
        }
    }
    return exited_ ? ended_as_ : std::string("the target still running");
}

void PilTarget::fail(const std::string& what, const unsigned char* received, std::size_t count) {
    // A child that closed its output has usually exited or is about to: give it a moment.
    for (int i = 0; i < 20 && !exited_; ++i) {
        drain_stderr();
        child_state();
        if (!exited_) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    drain_stderr();
    std::string message = "PIL target '" + settings_.command + "' (" + config_name_ + ", at step " +
                          std::to_string(next_step_) + "): " + what;
    if (received != nullptr) message += "; received " + hex_and_text(received, count);
    message += "; " + (exited_ ? "the target ended with " + child_state()
                               : std::string("the target was still running (now stopped)"));
    std::string tail = stderr_tail_;
    while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
    message += tail.empty() ? "; nothing on its stderr" : "; its stderr: " + tail;
    throw PilError(message);
}

}  // namespace pide::sim
