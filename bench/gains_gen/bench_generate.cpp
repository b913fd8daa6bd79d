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
#include <spawn.h>
#include <sys/resource.h>
#include <fcntl.h>
#include <sys/wait.h>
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

extern char** environ;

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

/// Runs the generator once; wall and child CPU seconds, false when it failed.
bool run_process(const std::string& exe, const fs::path& config, const fs::path& out, double& wall, double& cpu) {
    std::vector<std::string> args{exe, "--config", config.string(), "--out", out.string()};
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return false;
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) return false;
    wall = seconds_since(start);
    cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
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
        double wall = 0.0, cpu = 0.0;
        if (!run_process(PIDE_GAINS_GEN, config_file, root / "gains.hpp", wall, cpu)) {
            std::fprintf(stderr, "bench_generate: %s failed\n", PIDE_GAINS_GEN);
            return 1;
        }
        walls.push_back(wall);
        cpus.push_back(cpu);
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
