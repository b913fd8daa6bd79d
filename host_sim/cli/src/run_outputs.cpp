#include "pide/host_sim/run_outputs.hpp"

#include <algorithm>
#include <cmath>

#include "pide/host_sim/csv_output.hpp"
#include "pide/host_sim/run_plots.hpp"
#include "pide/gains/atomic_file.hpp"

namespace pide::host_sim {

const std::vector<std::string>& run_output_files() {
    static const std::vector<std::string> names{"trace.csv",         "field.csv",    "field_matrix.csv",
                                                "summary.txt",       "summary.json", "field_map.svg",
                                                "field_surface.svg", "norm.svg",     "input.svg"};
    return names;
}

RunSummary write_run_outputs(const std::filesystem::path& dir, const pide::sim::RunResult& result, double period_s,
                             const std::string& caption, pide::sim::Scenario scenario, const std::string& faults) {
    RunSummary summary = summarize(result, period_s);
    summary.faults = faults;
    const RunPlots plots = make_run_plots(result, caption, scenario);
    using pide::gains::write_file_atomic;
    write_file_atomic(dir / "trace.csv", trace_csv(result));
    write_file_atomic(dir / "field.csv", field_csv(result.field));
    write_file_atomic(dir / "field_matrix.csv", field_matrix_csv(result.field));
    write_file_atomic(dir / "summary.txt", "# " + caption + "\n" + summary_text(summary));
    write_file_atomic(dir / "summary.json", summary_json(summary, caption));
    write_file_atomic(dir / "field_map.svg", plots.field_map_svg);
    write_file_atomic(dir / "field_surface.svg", plots.field_surface_svg);
    write_file_atomic(dir / "norm.svg", plots.norm_svg);
    write_file_atomic(dir / "input.svg", plots.input_svg);
    return summary;
}

std::size_t field_times_for(double t_end_s) {
    const double samples = std::round(t_end_s / 0.05);
    return static_cast<std::size_t>(std::clamp(samples, 2.0, 600.0)) + 1;
}

}  // namespace pide::host_sim
