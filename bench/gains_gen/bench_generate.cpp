// bench_generate: the whole `gains_gen` process against the same work done warm
// in this process, on the paper's case (ii) (configs/paper_case_ii.conf) at a
// fixed grid = 1000 (separable f: the low-rank path).
//
//   generate_warm_*  pide::gains::generate() on the loaded configuration, after
//                    one untimed call (fresh memory, first-touch page faults);
//   generate_first   that first call;
//   process_*        posix_spawn of gains_gen --config FILE --out FILE and
//                    waiting for it: wall time, and its user + system CPU time.
// Minimum and median of 9 runs each; the ratio of the minima is taken in the
// same run. Output: `name = value unit` lines.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pide/gains/config.hpp"
#include "pide/gains/generate.hpp"
#include "process_run.hpp"

namespace {

namespace fs = std::filesystem;
constexpr int kRuns = 9;

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Stats {
    double min = 0.0;
    double median = 0.0;
};

Stats stats_of(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return {values.front(), values[values.size() / 2]};
}

}  // namespace

int main() {
    const fs::path root = fs::temp_directory_path() / ("bench_generate_" + std::to_string(::getpid()));
    fs::create_directories(root);
    const fs::path config_file = root / "case_ii_grid_1000.conf";
    {
        std::ifstream in(PIDE_SOURCE_DIR "/configs/paper_case_ii.conf");
        std::ostringstream text;
        text << in.rdbuf() << "grid = 1000\n";
        std::ofstream(config_file) << text.str();
    }
    const pide::gains::Config config = pide::gains::load_config(config_file);

    double checksum = 0.0;
    auto start = std::chrono::steady_clock::now();
    checksum += pide::gains::generate(config).tables.j1.front();
    std::printf("generate_first_wall = %.4f s\n", seconds_since(start));
    std::vector<double> warm;
    for (int run = 0; run < kRuns; ++run) {
        start = std::chrono::steady_clock::now();
        checksum += pide::gains::generate(config).tables.j1.front();
        warm.push_back(seconds_since(start));
    }
    const Stats warm_stats = stats_of(warm);
    std::printf("generate_warm_wall_min = %.4f s\n", warm_stats.min);
    std::printf("generate_warm_wall_median = %.4f s\n", warm_stats.median);

    std::vector<double> walls, cpus;
    for (int run = 0; run < kRuns; ++run) {
        pide::bench::ProcessTime time;
        if (!pide::bench::run_process(
                {PIDE_GAINS_GEN, "--config", config_file.string(), "--out", (root / "gains.hpp").string()}, time)) {
            std::fprintf(stderr, "bench_generate: %s failed\n", PIDE_GAINS_GEN);
            return 1;
        }
        walls.push_back(time.wall_seconds);
        cpus.push_back(time.cpu_seconds);
    }
    const Stats wall_stats = stats_of(walls);
    const Stats cpu_stats = stats_of(cpus);
    std::printf("process_wall_min = %.4f s\n", wall_stats.min);
    std::printf("process_wall_median = %.4f s\n", wall_stats.median);
    std::printf("process_cpu_min = %.4f s\n", cpu_stats.min);
    std::printf("process_cpu_median = %.4f s\n", cpu_stats.median);
    std::printf("process_over_warm_generate_wall = %.3f 1\n", wall_stats.min / warm_stats.min);
    std::printf("checksum = %.6g 1\n", checksum);
    fs::remove_all(root);
    return 0;
}
