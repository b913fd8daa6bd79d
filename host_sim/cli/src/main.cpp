#include <iostream>
#include <string_view>
#include <vector>

#include "pide/cli/app.hpp"

int main(int argc, char** argv) {
    std::vector<std::string_view> args(argv + 1, argv + argc);
    return pide::cli::run_app(args, std::cout, std::cerr);
}
