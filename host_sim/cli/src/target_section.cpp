#include "pide/host_sim/target_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unistd.h>
#include <vector>

#include "pide/host_sim/options.hpp"
#include "pide/host_sim/paper_figures.hpp"
#include "pide/host_sim/pil_load.hpp"
#include "pide/host_sim/run_outputs.hpp"
#include "pide/host_sim/run_plots.hpp"
#include "pide/gains/atomic_file.hpp"
#include "pide/plot/line_chart.hpp"
#include "pide/plot/text_format.hpp"
#include "pide/sim/run.hpp"

namespace pide::host_sim {

namespace {

using pide::plot::compact_number;

struct TargetRun {
    const char* host_folder;
    const char* config_file;
    const char* label;
    const char* sentence;  ///< the label starting a sentence
};
constexpr TargetRun kTargetRuns[] = {
    {"case_i_compensated", "paper_case_i.conf", "case (i), 101 sensors", "Case (i), 101 sensors"},
    {"case_i_outlet", "paper_case_i_outlet.conf", "case (i), outlet sensor only", "Case (i), outlet sensor only"},
};

constexpr const char* kQemuArguments =
    " -machine mps2-an386 -nographic -monitor none -serial null -semihosting-config enable=on,target=native "
    "-icount shift=7 -kernel ";

/// Single quotes for /bin/sh.
std::string shell_quoted(const std::string& text) {
    std::string out = "'";
    for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

IndexSection skipped(const std::string& why) {
    IndexSection section;
    section.id = "target";
    section.heading = "On the target";
    section.text = "Skipped: " + why +
                   ". With them, this section runs case (i) (101 sensors and the outlet sensor only) with the "
                   "controller on the emulated Cortex-M4F (processor-in-the-loop: host_sim --paper --pil-images DIR, "
                   "qemu-system-arm on PATH) and compares it with the host runs above; the cortex-m4f preset's "
                   "tests do the same at T = 0.01, and docs/results.md section 9 gives the figures.";
    return section;
}

double max_abs_input_difference(const pide::sim::RunResult& a, const pide::sim::RunResult& b) {
    double d = 0.0;
    for (std::size_t k = 0; k < std::min(a.trace.size(), b.trace.size()); ++k)
        d = std::max(d, std::fabs(a.trace[k].input - b.trace[k].input));
    return a.trace.size() == b.trace.size() ? d : INFINITY;
}

double max_abs_input(const pide::sim::RunResult& r) {
    double m = 0.0;
    for (const auto& row : r.trace) m = std::max(m, std::fabs(row.input));
    return m;
}

}  // namespace

const std::map<std::string, std::string>& paper_pil_images() {
    static const std::map<std::string, std::string> images{
        {"case_i_compensated", "pide_paper_case_i_pil.elf"},
        {"case_i_outlet", "pide_paper_case_i_outlet_pil.elf"},
    };
    return images;
}

std::optional<std::filesystem::path> find_on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return std::nullopt;
    const std::string all = path;
    std::size_t from = 0;
    while (from <= all.size()) {
        const std::size_t colon = std::min(all.find(':', from), all.size());
        const std::filesystem::path candidate = std::filesystem::path(all.substr(from, colon - from)) / name;
        if (colon > from && ::access(candidate.c_str(), X_OK) == 0) return candidate;
        from = colon + 1;
    }
    return std::nullopt;
}

IndexSection write_target_section(const std::filesystem::path& out_dir,
                                  const std::map<std::string, pide::sim::RunResult>& results,
                                  const std::map<std::string, pide::gains::Config>& configs,
                                  const std::optional<std::filesystem::path>& images_dir) {
    if (!images_dir)
        return skipped(
            "no PIL images were given (the default build gives them when the Cortex-M4F "
            "cross toolchain and qemu-system-arm are installed)");
    const std::optional<std::filesystem::path> qemu = find_on_path("qemu-system-arm");
    if (!qemu) return skipped("qemu-system-arm is not on PATH");
    for (const TargetRun& run : kTargetRuns) {
        const std::filesystem::path image = *images_dir / paper_pil_images().at(run.host_folder);
        if (!std::filesystem::is_regular_file(image)) return skipped("the PIL image " + image.string() + " is missing");
    }

    pide::plot::LineChart norms = comparison_chart("||u(t)||: the controller on the host and on the target (PIL)",
                                                   pide::plot::Scale::log10, norm_label);
    std::string text =
        "Processor-in-the-loop: the compensated case (i) runs once more with the controller on the emulated "
        "Cortex-M4F (QEMU mps2-an386, the generated header's controller in float, built for the target), host_sim's "
        "plant sending the samples over semihosting every period and applying the U that comes back (host_sim --pil). "
        "The target's instructions per step are counted exactly (QEMU -icount shift=7); the CPU load takes them as "
        "cycles at " +
        compact_number(kDefaultCpuHz / 1e6, 4) + " MHz.";
    for (const TargetRun& run : kTargetRuns) {
        const pide::gains::Config& config = configs.at(run.config_file);
        const pide::sim::RunResult& host = results.at(run.host_folder);
        pide::sim::RunSettings settings;
        settings.t_end_s = host.trace.empty() ? 30.0 : host.trace.back().t_s;
        settings.field_times = field_times_for(settings.t_end_s);
        settings.field_points = field_points;
        const std::string command = shell_quoted(qemu->string()) + kQemuArguments +
                                    shell_quoted((*images_dir / paper_pil_images().at(run.host_folder)).string());
        pide::sim::RunResult pil = pide::sim::run_pil(config, settings, {command, kDefaultPilTimeout, kDefaultCpuHz});
        const std::string folder = std::string(run.host_folder) + "_pil";
        write_run_outputs(out_dir / folder, pil, config.period_s, std::string(run.label) + ", on the target (PIL)",
                          pide::sim::Scenario::compensated);
        const PilLoad load = pil_load(*pil.pil, config.period_s);
        const double du = max_abs_input_difference(pil, host), u_max = max_abs_input(host);
        text += " " + std::string(run.sentence) + ", T = " + compact_number(config.period_s) +
                ": max |dU| = " + compact_number(du, 2) + " = " + compact_number(u_max > 0.0 ? du / u_max : 0.0, 2) +
                " of max |U|; ||u|| at t = " + compact_number(settings.t_end_s, 3) + ": " +
                compact_number(host.trace.back().u_norm, 3) + " (host), " + compact_number(pil.trace.back().u_norm, 3) +
                " (target); instructions per step " + compact_number(load.min_instructions, 6) + " / " +
                compact_number(load.mean_instructions, 6) + " / " + compact_number(load.max_instructions, 6) +
                " (min / mean / max), CPU load " + compact_number(load.load_percent, 3) + " % of the period (mean " +
                compact_number(load.mean_load_percent, 3) + " %).";
        pide::plot::Series host_series = norm_series(host, std::string(run.label) + ", host");
        pide::plot::Series pil_series = norm_series(pil, std::string(run.label) + ", target");
        for (pide::plot::Series* s : {&host_series, &pil_series}) {
            pide::plot::apply_series_style(*s, norms.series.size());
            norms.series.push_back(std::move(*s));
        }
    }
    IndexSection section;
    section.id = "target";
    section.heading = "On the target";
    section.text = text;
    section.links.push_back({"Runs on the target",
                             {{"case_i_compensated_pil/summary.txt", "case (i), 101 sensors"},
                              {"case_i_outlet_pil/summary.txt", "case (i), outlet sensor only"}}});
    const IndexFigure figure{"target_norms.svg",
                             "||u(t)|| with the controller on the host and on the emulated Cortex-M4F, case (i), "
                             "101 sensors and the outlet sensor only."};
    pide::gains::write_file_atomic(out_dir / figure.file, pide::plot::render_line_chart(norms));
    section.figures.push_back(figure);
    return section;
}

}  // namespace pide::host_sim
