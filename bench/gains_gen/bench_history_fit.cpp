// bench_history_fit: the whole `gains_gen` process with `history_sums = exponential` against
// the same configuration with `history_sums = direct`, for the four paper configurations
// (configs/paper_case_{i,ii}{,_outlet}.conf with that line added), in the same run.
//
//   <case>_direct_wall_min, <case>_exponential_wall_min   wall time of the process;
//   <case>_direct_cpu_min, <case>_exponential_cpu_min     its user + system CPU time;
//   <case>_history_fit_min        the history fit's share (history_seconds of --report);
//   <case>_exponential_over_direct_wall, ..._cpu          the ratios of the minima.
// Minimum over N runs each (first argument, default 5) and at least kBusySeconds of runs (the
// fast state-feedback configurations run a few dozen times), the two settings alternating, so
// that the load of other processes falls on both; a second argument names another gains_gen
// build to measure. Output: `name = value unit` lines.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "process_run.hpp"

namespace {

namespace fs = std::filesystem;
constexpr double kBusySeconds = 2.0;  ///< wall time of each setting's runs, at least
constexpr int kMaxRuns = 200;

/// The configuration file with one line appended, written to path.
void write_variant(const fs::path& source, const std::string& line, const fs::path& path) {
    std::ifstream in(source);
    std::ostringstream text;
    text << in.rdbuf() << "\n" << line << "\n";
    std::ofstream(path) << text.str();
}

/// history_seconds of a --report file (NaN when missing).
double history_seconds(const fs::path& report) {
    std::ifstream in(report);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string json = text.str();
    const std::string key = "\"history_seconds\":";
    const std::size_t at = json.find(key);
    if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
    return std::strtod(json.c_str() + at + key.size(), nullptr);
}

struct Minima {
    int runs = 0;
    double total_wall = 0.0;
    double wall = std::numeric_limits<double>::infinity();
    double cpu = std::numeric_limits<double>::infinity();
    double fit = std::numeric_limits<double>::infinity();
};

/// One run of gains_gen on config; false when it failed.
bool run_once(const std::string& gains_gen, const fs::path& config, const fs::path& root, Minima& minima) {
    pide::bench::ProcessTime time;
    const fs::path report = root / "report.json";
    if (!pide::bench::run_process({gains_gen, "--config", config.string(), "--out", (root / "gains.hpp").string(),
                                   "--report", report.string()},
                                  time))
        return false;
    ++minima.runs;
    minima.total_wall += time.wall_seconds;
    minima.wall = std::min(minima.wall, time.wall_seconds);
    minima.cpu = std::min(minima.cpu, time.cpu_seconds);
    minima.fit = std::min(minima.fit, history_seconds(report));
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    const std::string gains_gen = argc > 2 ? argv[2] : PIDE_GAINS_GEN;
    const fs::path root = fs::temp_directory_path() / ("bench_history_fit_" + std::to_string(::getpid()));
    fs::create_directories(root);
    for (const char* name : {"case_i", "case_ii", "case_i_outlet", "case_ii_outlet"}) {
        const fs::path source = fs::path(PIDE_SOURCE_DIR) / "configs" / ("paper_" + std::string(name) + ".conf");
        const fs::path direct_config = root / "direct.conf", exponential_config = root / "exponential.conf";
        write_variant(source, "history_sums = direct", direct_config);
        write_variant(source, "history_sums = exponential", exponential_config);
        Minima direct, exponential;
        while (direct.runs < kMaxRuns &&
               (direct.runs < runs || std::min(direct.total_wall, exponential.total_wall) < kBusySeconds)) {
            if (!run_once(gains_gen, direct_config, root, direct) ||
                !run_once(gains_gen, exponential_config, root, exponential)) {
                std::fprintf(stderr, "bench_history_fit: %s failed on %s\n", gains_gen.c_str(), source.c_str());
                fs::remove_all(root);
                return 1;
            }
        }
        std::printf("%s_runs = %d 1\n", name, direct.runs);
        std::printf("%s_direct_wall_min = %.4f s\n", name, direct.wall);
        std::printf("%s_exponential_wall_min = %.4f s\n", name, exponential.wall);
        std::printf("%s_direct_cpu_min = %.4f s\n", name, direct.cpu);
        std::printf("%s_exponential_cpu_min = %.4f s\n", name, exponential.cpu);
        std::printf("%s_history_fit_min = %.4f s\n", name, exponential.fit);
        std::printf("%s_exponential_over_direct_wall = %.3f 1\n", name, exponential.wall / direct.wall);
        std::printf("%s_exponential_over_direct_cpu = %.3f 1\n", name, exponential.cpu / direct.cpu);
    }
    fs::remove_all(root);
    return 0;
}
