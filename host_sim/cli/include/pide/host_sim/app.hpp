// pide/host_sim/app.hpp - host_sim's entry point, testable without a process.
//
// run_app(args, out, err) parses the options, runs the mode and maps errors to
// exit codes:
//   0  success (verify: accepted)
//   2  usage error, configuration error (pide::gains::ConfigError), an input
//      the simulator refuses (std::invalid_argument), an unwritable output
//   3  verify: growth per unit time not below 1 with margin; a run that
//      produced a non-finite value; a numerical failure of the gain
//      generation (pide::gains::NumericalError)
//   4  verify: inconclusive (the power iteration's last windows disagree)
//   1  anything else
// Messages go to err, prefixed "host_sim: ".
#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace pide::host_sim {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_usage = 2;
inline constexpr int exit_rejected = 3;
inline constexpr int exit_inconclusive = 4;

int run_app(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace pide::host_sim
