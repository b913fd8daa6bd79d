// pide/sim/pil_target.hpp - the controller on the target, as host_sim's law:
// a child process (the emulator running a PIL image, firmware/target/pil_main.cpp)
// spoken to over its stdin and stdout in the frames of pide/pil_protocol.hpp.
//
//     PilTarget target(settings, expected)   starts `/bin/sh -c COMMAND` in its own process
//                                            group, reads the hello, checks the image's
//                                            config_digest, sensor count and protocol version
//     target.preload(input_at_lag, outlet_at_lag)   answers the lags the target asks for
//     target.step(samples)                   sends the M samples, returns the U that comes back
//     target.finish()                        sends the end frame, waits for exit status 0
//
// It has the firmware controller's step / preload / last_applied / last_status,
// so the loop's templates (loop_setup.hpp) drive it as they drive the host's.
// Every wait for the child is bounded by settings.reply_timeout_s; a timeout, a
// child that exits or closes its output, and a frame that is not the one
// expected throw PilError with the step, what was awaited, the bytes received
// and the child's last stderr. The destructor kills the process group of a child
// still running. SIGPIPE is ignored while a target is alive (a dead child's pipe
// then fails the write with EPIPE, reported as PilError).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pide/controller_core.hpp"
#include "pide/status.hpp"

namespace pide::sim {

class PilError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct PilSettings {
    std::string command;            ///< run by /bin/sh -c
    double reply_timeout_s = 10.0;  ///< the longest wait for one frame (or for the exit)
    double cpu_hz = 168e6;          ///< the target's clock, for the deadline check (not sent)
};

/// What the image must have been built for.
struct PilExpectation {
    std::uint64_t config_digest = 0;
    std::size_t sensor_count = 0;  ///< 1 for outlet feedback
    std::string config_name;       ///< for messages
};

class PilTarget {
public:
    PilTarget(const PilSettings& settings, const PilExpectation& expected);
    ~PilTarget();
    PilTarget(const PilTarget&) = delete;
    PilTarget& operator=(const PilTarget&) = delete;

    void preload(const std::function<double(std::size_t)>& input_at_lag,
                 const std::function<double(std::size_t)>& outlet_at_lag, pide::PastInput past = pide::PastInput::held);
    double step(const double* samples);
    double last_applied() const { return last_applied_; }
    pide::StepStatus last_status() const { return last_status_; }
    void finish();

    const std::vector<std::uint32_t>& step_instructions() const { return instructions_; }
    double ticks_per_instruction() const { return ticks_per_instruction_; }
    std::size_t scalar_bytes() const { return scalar_bytes_; }

private:
    void read_exact(unsigned char* data, std::size_t count, const std::string& awaiting);
    void write_all(const unsigned char* data, std::size_t count, const std::string& sending);
    [[noreturn]] void fail(const std::string& what, const unsigned char* received, std::size_t count);
    void drain_stderr();
    std::string child_state();

    PilSettings settings_;
    std::string config_name_;
    int pid_ = -1;
    int to_child_ = -1, from_child_ = -1, child_stderr_ = -1;
    std::string stderr_tail_;
    bool exited_ = false;
    int exit_status_ = 0;
    std::string ended_as_;
    std::size_t sensor_count_ = 0;
    std::size_t scalar_bytes_ = 0;
    double ticks_per_instruction_ = 0.0;
    std::uint32_t next_step_ = 0;
    double last_applied_ = 0.0;
    pide::StepStatus last_status_;
    std::vector<std::uint32_t> instructions_;
    std::vector<unsigned char> frame_;
    void (*previous_sigpipe_)(int) = nullptr;
};

}  // namespace pide::sim
