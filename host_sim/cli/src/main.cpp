#include <iostream>
#include <string_view>
#include <vector>

#include "pide/host_sim/app.hpp"
#include "pide/gains/interrupt_cleanup.hpp"

int main(int argc, char** argv) {
    pide::gains::install_interrupt_cleanup();  // SIGINT, SIGTERM: remove the scratch folder, then stop
    std::vector<std::string_view> args(argv + 1, argv + argc);
    return pide::host_sim::run_app(args, std::cout, std::cerr);
}
