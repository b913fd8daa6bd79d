// For check_namespaces.cmake: reads candidate names, one a line, and prints
// those that the `namespace` key of a configuration accepts.
#include <fstream>
#include <iostream>
#include <string>

#include "pide/gains/config.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: gains_namespace_filter NAMES_FILE\n";
        return 2;
    }
    std::ifstream names(argv[1]);
    if (!names) {
        std::cerr << "gains_namespace_filter: cannot read " << argv[1] << '\n';
        return 2;
    }
    const std::string plant = "c = 0\nf = 0\nD1 = 1\nD2 = 2\nperiod = 0.1\nsensors = 11\nnamespace = ";
    for (std::string name; std::getline(names, name);) {
        if (name.empty()) continue;
        try {
            (void)pide::gains::parse_config(plant + name + "\n", "names.conf");
            std::cout << name << '\n';
        } catch (const pide::gains::ConfigError&) {}
    }
    return 0;
}
