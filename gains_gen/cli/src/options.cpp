#include "options.hpp"

namespace pide::gains_cli {

const char* usage_text() {
    return "usage: gains_gen --config FILE --out HEADER [--csv DIR] [--report FILE.json]\n"
           "  --config FILE    plant configuration (key = value lines)\n"
           "  --out HEADER     the constexpr gains header to write\n"
           "  --csv DIR        also write J1.csv, G1.csv, J0.csv, K.csv, J.csv into DIR\n"
           "                   (feedback = outlet: K.csv, J.csv, P1.csv, P.csv, KY.csv, KU.csv)\n"
           "  --report FILE    also write a JSON report (grid, error estimate, solve time)\n"
           "exit codes: 0 ok, 2 usage or configuration error, 3 numerical failure\n";
}

Options parse_options(const std::vector<std::string>& arguments) {
    Options options;
    std::optional<std::string> config, header;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& option = arguments[i];
        if (option == "--help" || option == "-h") {
            options.help = true;
            continue;
        }
        std::optional<std::string>* target = nullptr;
        if (option == "--config") target = &config;
        else if (option == "--out") target = &header;
        else if (option == "--csv") target = &options.csv_directory;
        else if (option == "--report") target = &options.report_path;
        else throw UsageError("unknown option '" + option + "'");
        if (i + 1 == arguments.size() || arguments[i + 1].empty())
            throw UsageError("option '" + option + "' needs a value");
        if (target->has_value()) throw UsageError("option '" + option + "' given twice");
        *target = arguments[++i];
    }
    if (options.help) return options;
    if (!config) throw UsageError("missing --config FILE");
    if (!header) throw UsageError("missing --out HEADER");
    options.config_path = *config;
    options.header_path = *header;
    return options;
}

}  // namespace pide::gains_cli
