// gains_gen: plant configuration -> constexpr gains header (pide/gains_cli/app.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "pide/gains/interrupt_cleanup.hpp"
#include "pide/gains_cli/app.hpp"

int main(int argc, char** argv) {
    pide::gains::install_interrupt_cleanup();  // SIGINT, SIGTERM: remove the scratch files, then stop
    return pide::gains_cli::run(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
