#include <ostream>
#include <stdexcept>

#include "pide/cli/modes.hpp"

namespace pide::cli {

int run_sweep(const Options&, std::ostream&) {
    throw std::runtime_error("--sweep is not available in this build yet");
}

}  // namespace pide::cli
