#include <iostream>
#include <string_view>
#include <vector>

#include "pide/cli/app.hpp"
#include "pide/gains/interrupt_cleanup.hpp"

int main(int argc, char** argv) {
    pide::gains::install_interrupt_cleanup();  // SIGINT, SIGTERM: remove the scratch folder, then stop
    std::vector<std::string_view> args(argv + 1, argv + argc);
    return pide::cli::run_app(args, std::cout, std::cerr);
}
