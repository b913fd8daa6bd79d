#include "pide/host_sim/app.hpp"

#include <ostream>

#include "pide/host_sim/modes.hpp"
#include "pide/host_sim/options.hpp"
#include "pide/gains/atomic_file.hpp"
#include "pide/gains/config.hpp"
#include "pide/gains/generate.hpp"
#include "pide/project_version.hpp"

namespace pide::host_sim {

int run_app(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    try {
        const Options options = parse_options(args);
        switch (options.mode) {
        case Mode::help: out << usage_text(); return exit_ok;
        case Mode::version: out << "host_sim " << pide::kProjectVersion << "\n"; return exit_ok;
        case Mode::run: return run_single(options, out);
        case Mode::paper: return run_paper_mode(options, out);
        case Mode::verify: return run_verify(options, out);
        case Mode::sweep: return run_sweep(options, out);
        case Mode::repair: return run_repair(options, out);
        }
        return exit_failure;
    } catch (const UsageError& e) {
        err << "host_sim: " << e.what() << "\n";
        return exit_usage;
    } catch (const pide::gains::ConfigError& e) {
        err << "host_sim: " << e.what() << "\n";
        return exit_usage;
    } catch (const pide::gains::OutputError& e) {
        err << "host_sim: " << e.what() << "\n";
        return exit_usage;
    } catch (const std::invalid_argument& e) {
        err << "host_sim: " << e.what() << "\n";
        return exit_usage;
    } catch (const pide::gains::NumericalError& e) {
        err << "host_sim: " << e.what() << "\n";
        return exit_rejected;
    } catch (const std::exception& e) {
        err << "host_sim: " << e.what() << "\n";
        return exit_failure;
    }
}

}  // namespace pide::host_sim
