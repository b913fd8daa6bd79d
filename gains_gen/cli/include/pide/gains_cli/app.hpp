// pide/gains_cli/app.hpp - the gains_gen command as a function, so that tests
// run it in-process; gains_gen's main() only forwards its arguments.
//
//     gains_gen --config FILE --out HEADER [--csv DIR] [--report FILE.json]
//
// Exit codes: 0 success, 2 usage, configuration or output error, 3 numerical failure.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace pide::gains_cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitNumerical = 3;

/// Runs gains_gen with `arguments` (without the program name); the summary
/// and the usage text go to out, errors to err. Returns the exit code.
int run(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);

}  // namespace pide::gains_cli
