#include <ostream>

#include "pide/cli/app.hpp"
#include "pide/cli/modes.hpp"
#include "pide/cli/sweep_outputs.hpp"
#include "pide/gains/atomic_file.hpp"
#include "pide/gains/config.hpp"
#include "pide/plot/text_format.hpp"
#include "pide/sim/verify.hpp"

namespace pide::cli {

std::vector<double> default_sweep_offsets_s() { return parse_range("--d1-offsets", "-0.2:0.2:5"); }

int run_sweep(const Options& options, std::ostream& out) {
    const pide::gains::Config config = pide::gains::load_config(options.config);
    pide::sim::SweepSettings settings;
    settings.d1_offsets_s = options.d1_offsets_s.empty() ? default_sweep_offsets_s() : options.d1_offsets_s;
    settings.d2_offsets_s = options.d2_offsets_s.empty() ? default_sweep_offsets_s() : options.d2_offsets_s;
    settings.periods_s = options.periods_s;
    if (options.t_end_s) settings.t_end_s = *options.t_end_s;
    if (options.seed) settings.seed = *options.seed;
    const pide::sim::SweepResult result = pide::sim::sweep(config, settings);

    const double accept_below = 1.0 - pide::sim::VerifySettings{}.margin;
    pide::gains::write_file_atomic(options.out / "sweep.csv", sweep_csv(result));
    out << "period d1_offset d2_offset growth accepted\n";
    using pide::plot::compact_number;
    for (const auto& p : result.points) {
        out << compact_number(p.period_s) << " " << compact_number(p.d1_offset_s) << " "
            << compact_number(p.d2_offset_s) << " " << compact_number(p.growth_per_unit_time, 5) << " "
            << (p.accepted ? "yes" : "no") << "\n";
    }
    out << "wrote " << (options.out / "sweep.csv").string();
    for (const SweepPlot& plot : sweep_plots(result, options.config.filename().string(), accept_below)) {
        pide::gains::write_file_atomic(options.out / plot.file, plot.svg);
        out << " " << (options.out / plot.file).string();
    }
    out << "\n";
    return exit_ok;
}

}  // namespace pide::cli
