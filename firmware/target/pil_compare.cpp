// Host tool of the PIL tests: compares the trace.csv of a host run with the
// trace.csv of the PIL run of the same configuration (host_sim --pil):
//
//     same sample instants, row by row;
//     max_k |U_pil - U_host| <= 1e-4 max_k |U_host|;
//     ||u|| at the last row: within a factor 10 of the host's, or both <= 1e-6 of the host's peak;
//     the PIL trace has an instructions column with a count > 0 on every row.
//
//     pil_compare HOST_TRACE PIL_TRACE     prints the figures; exit 0 pass, 1 fail, 2 unreadable
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Trace {
    std::vector<double> t, norm, input, instructions;
    bool has_instructions = false;
};

bool read_trace(const char* path, Trace& trace) {
    std::ifstream in(path);
    std::string line;
    if (!in || !std::getline(in, line)) return false;
    std::vector<std::string> header;
    std::stringstream names(line);
    for (std::string name; std::getline(names, name, ',');) header.push_back(name);
    const auto column = [&](const char* name) {
        return static_cast<long>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    const long t = column("t"), norm = column("u_norm"), input = column("U"), count = column("instructions");
    const long columns = static_cast<long>(header.size());
    if (t >= columns || norm >= columns || input >= columns) return false;
    trace.has_instructions = count < columns;
    while (std::getline(in, line)) {
        std::vector<double> cells;
        std::stringstream row(line);
        for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
        if (static_cast<long>(cells.size()) != columns) return false;
        trace.t.push_back(cells[static_cast<std::size_t>(t)]);
        trace.norm.push_back(cells[static_cast<std::size_t>(norm)]);
        trace.input.push_back(cells[static_cast<std::size_t>(input)]);
        if (trace.has_instructions) trace.instructions.push_back(cells[static_cast<std::size_t>(count)]);
    }
    return !trace.t.empty();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: pil_compare HOST_TRACE PIL_TRACE\n");
        return 2;
    }
    Trace host, pil;
    if (!read_trace(argv[1], host) || !read_trace(argv[2], pil)) {
        std::fprintf(stderr, "pil_compare: cannot read %s or %s as a trace\n", argv[1], argv[2]);
        return 2;
    }
    bool pass = true;
    if (host.t.size() != pil.t.size()) {
        std::printf("FAIL: %zu host rows, %zu PIL rows\n", host.t.size(), pil.t.size());
        return 1;
    }
    double max_du = 0.0, max_u = 0.0, peak = 0.0;
    for (std::size_t k = 0; k < host.t.size(); ++k) {
        if (std::fabs(host.t[k] - pil.t[k]) > 1e-9 * (1.0 + std::fabs(host.t[k]))) {
            std::printf("FAIL: row %zu at t = %.9g (host) and %.9g (PIL)\n", k, host.t[k], pil.t[k]);
            return 1;
        }
        max_du = std::max(max_du, std::fabs(pil.input[k] - host.input[k]));
        max_u = std::max(max_u, std::fabs(host.input[k]));
        peak = std::max(peak, host.norm[k]);
    }
    const double host_end = host.norm.back(), pil_end = pil.norm.back();
    std::printf("pil_max_abs_du = %.6g\npil_max_abs_u = %.6g\npil_max_abs_du_over_max_abs_u = %.6g (limit 1e-4)\n",
                max_du, max_u, max_u > 0.0 ? max_du / max_u : 0.0);
    std::printf("pil_end_t = %.6g\nhost_end_norm = %.6g\npil_end_norm = %.6g\nhost_peak_norm = %.6g\n", host.t.back(),
                host_end, pil_end, peak);
    if (!(max_du <= 1e-4 * max_u)) {
        std::printf("FAIL: max |dU| above 1e-4 of max |U|\n");
        pass = false;
    }
    const bool both_small = host_end <= 1e-6 * peak && pil_end <= 1e-6 * peak;
    const bool within_ten = pil_end <= 10.0 * host_end && host_end <= 10.0 * pil_end;
    if (!(both_small || within_ten)) {
        std::printf("FAIL: ||u|| at the end neither within 10x of the host's nor both <= 1e-6 of the peak\n");
        pass = false;
    }
    if (!pil.has_instructions || pil.instructions.size() != pil.t.size() ||
        *std::min_element(pil.instructions.begin(), pil.instructions.end()) <= 0.0) {
        std::printf("FAIL: the PIL trace lacks an instruction count > 0 on every row\n");
        pass = false;
    }
    return pass ? 0 : 1;
}
