#include "options.hpp"

#include "pide/gains/nearest_name.hpp"

namespace pide::gains_cli {

const char* usage_text() {
    return "usage: gains_gen --config FILE --out HEADER [--csv DIR] [--report FILE.json]\n"
           "                 [--c-header FILE.h --c-source FILE.cpp [--c-prefix NAME]]\n"
           "       gains_gen --repair --out HEADER [--csv DIR] [--report FILE.json] [--c-header FILE.h --c-source "
           "FILE.cpp]\n"
           "       gains_gen --help | --version\n"
           "  --config FILE    plant configuration (key = value lines)\n"
           "  --out HEADER     the constexpr gains header to write\n"
           "  --csv DIR        also write J1.csv, G1.csv, J0.csv, K.csv, J.csv into DIR\n"
           "                   (feedback = outlet: K.csv, J.csv, P1.csv, P.csv, KY.csv, KU.csv)\n"
           "  --report FILE    also write a JSON report (grid, error estimate, solve time)\n"
           "  --c-header FILE  also write the C interface (CMSIS style, both feedback kinds): the C header\n"
           "  --c-source FILE  and its C++ source (includes HEADER and the controller's header)\n"
           "  --c-prefix NAME  prefix of its type, functions (NAME_instance, NAME_step) and macros\n"
           "                   (NAME_SENSOR_COUNT, upper case);\n"
           "                   default: the configuration's namespace with '::' as '_'\n"
           "  --repair         only finish the commit of a killed run (HEADER.journal) and remove\n"
           "                   the scratch files of these outputs (every run does this first)\n"
           "  --version        print gains_gen's version\n"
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
        if (option == "--version") {
            options.version = true;
            continue;
        }
        if (option == "--repair") {
            if (options.repair) throw UsageError("option '--repair' given twice");
            options.repair = true;
            continue;
        }
        std::optional<std::string>* target = nullptr;
        if (option == "--config")
            target = &config;
        else if (option == "--out")
            target = &header;
        else if (option == "--csv")
            target = &options.csv_directory;
        else if (option == "--report")
            target = &options.report_path;
        else if (option == "--c-header")
            target = &options.c_header_path;
        else if (option == "--c-source")
            target = &options.c_source_path;
        else if (option == "--c-prefix")
            target = &options.c_prefix;
        else {
            static constexpr std::string_view known[] = {"--config",   "--out",      "--csv",  "--report", "--c-header",
                                                         "--c-source", "--c-prefix", "--help", "--version"};
            throw UsageError("unknown option '" + option + "'" + pide::gains::did_you_mean(option, known));
        }
        if (i + 1 == arguments.size() || arguments[i + 1].empty())
            throw UsageError("option '" + option + "' needs a value");
        if (target->has_value()) throw UsageError("option '" + option + "' given twice");
        *target = arguments[++i];
    }
    if (options.help || options.version) return options;
    if (!config && !options.repair) throw UsageError("missing --config FILE");
    if (!header) throw UsageError("missing --out HEADER");
    if (options.repair && (config || options.c_prefix))
        throw UsageError(std::string("--repair takes the outputs only, not ") + (config ? "--config" : "--c-prefix"));
    if (options.c_header_path.has_value() != options.c_source_path.has_value())
        throw UsageError(options.c_header_path ? "--c-header needs --c-source FILE"
                                               : "--c-source needs --c-header FILE");
    if (options.c_prefix && !options.c_header_path)
        throw UsageError("--c-prefix needs --c-header FILE and --c-source FILE");
    options.config_path = config.value_or("");
    options.header_path = *header;
    return options;
}

}  // namespace pide::gains_cli
