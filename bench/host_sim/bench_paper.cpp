// bench_paper: the wall time of the paper's experiment set (pide::host_sim::run_paper,
// the work of `host_sim --paper`) on one worker thread and on one per core, in
// the same run, and whether the two output folders are byte-for-byte identical.
// `bench_paper [PAIRS]` repeats the pair (one thread, then every core) PAIRS
// times (default 1) and reports minimum and median wall times; the ratio is of
// the minima. Prints `name = value unit`; exits non-zero when the outputs differ.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pide/host_sim/paper_experiments.hpp"

namespace {

namespace fs = std::filesystem;

double cpu_seconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct Timing {
    double wall_s = 0.0;
    double cpu_s = 0.0;
};

Timing time_paper(const fs::path& configs, const fs::path& out, const fs::path& page, std::size_t workers) {
    fs::remove_all(out);
    fs::create_directories(out);
    std::ostringstream progress;
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    pide::host_sim::run_paper(configs, out, progress, page, workers);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), cpu_seconds() - cpu_start};
}

std::map<std::string, std::string> folder_contents(const fs::path& root) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        files[fs::relative(entry.path(), root).generic_string()] =
            std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return files;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    const int pairs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1;
    const fs::path root = fs::temp_directory_path() / ("bench_paper_" + std::to_string(::getpid()));
    const fs::path configs = pide::host_sim::resolve_configs_dir(fs::path(PIDE_BENCH_CONFIGS_DIR));
    const fs::path page = root / "page";
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    std::printf("hardware_threads = %zu 1\n", cores);
    std::printf("paper_runs = %zu 1\n", pide::host_sim::paper_runs().size());
    std::vector<double> serial_wall, serial_cpu, parallel_wall, parallel_cpu;
    for (int pair = 0; pair < pairs; ++pair) {
        const Timing serial = time_paper(configs, root / "serial", page, 1);
        const Timing parallel = time_paper(configs, root / "parallel", page, 0);
        serial_wall.push_back(serial.wall_s);
        serial_cpu.push_back(serial.cpu_s);
        parallel_wall.push_back(parallel.wall_s);
        parallel_cpu.push_back(parallel.cpu_s);
    }
    const double serial_min = *std::min_element(serial_wall.begin(), serial_wall.end());
    const double parallel_min = *std::min_element(parallel_wall.begin(), parallel_wall.end());
    std::printf("paper_pairs = %d 1\n", pairs);
    std::printf("paper_one_thread_wall_min = %.3f s\n", serial_min);
    std::printf("paper_one_thread_wall_median = %.3f s\n", median(serial_wall));
    std::printf("paper_one_thread_cpu_median = %.3f s\n", median(serial_cpu));
    std::printf("paper_all_cores_wall_min = %.3f s\n", parallel_min);
    std::printf("paper_all_cores_wall_median = %.3f s\n", median(parallel_wall));
    std::printf("paper_all_cores_cpu_median = %.3f s\n", median(parallel_cpu));
    std::printf("paper_all_cores_over_one_thread_wall = %.3f 1\n", parallel_min / serial_min);
    const auto a = folder_contents(root / "serial");
    const auto b = folder_contents(root / "parallel");
    std::size_t differing = a.size() == b.size() ? 0 : 1;
    for (const auto& [name, bytes] : a) {
        const auto other = b.find(name);
        if (other == b.end() || other->second != bytes) ++differing;
    }
    std::printf("paper_output_files = %zu 1\n", a.size());
    std::printf("paper_output_files_differing = %zu 1\n", differing);
    fs::remove_all(root);
    return differing == 0 ? 0 : 1;
}
