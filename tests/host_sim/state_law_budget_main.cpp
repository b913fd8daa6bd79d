// state_law_budget: prints the state law's error budget (law_budget.hpp) for one configuration.
//
//     state_law_budget CONFIG [--period T] [--sensors M] [--t-end S] [--plant-grid N] [--terms CSV]
//                      [--rows K]
//
// One markdown row per variant: which terms are exact and where, m1, the input residual.
// --terms writes every term of every step of the law as generated (law_budget.hpp, TermRow).
#include "law_budget.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using pide::sim::budget::Term;
using pide::sim::budget::Variant;

struct Row {
    const char* label;
    Variant variant;
};

const std::vector<Row>& rows() {
    static const std::vector<Row> all = {
        {"the law as generated", {}},
        {"S exact at t_k", {Term::exact_now, Term::sampled, Term::sampled}},
        {"O exact at t_k", {Term::sampled, Term::exact_now, Term::sampled}},
        {"I exact at t_k", {Term::sampled, Term::sampled, Term::exact_now}},
        {"S + O exact at t_k", {Term::exact_now, Term::exact_now, Term::sampled}},
        {"S + O + I exact at t_k", {Term::exact_now, Term::exact_now, Term::exact_now}},
        {"S exact at t_k + T/2", {Term::exact_mid, Term::sampled, Term::sampled}},
        {"O exact at t_k + T/2", {Term::sampled, Term::exact_mid, Term::sampled}},
        {"I exact at t_k + T/2", {Term::sampled, Term::sampled, Term::exact_mid}},
        {"S + O exact at t_k + T/2", {Term::exact_mid, Term::exact_mid, Term::sampled}},
        {"S + O + I exact at t_k + T/2", {Term::exact_mid, Term::exact_mid, Term::exact_mid}},
        {"the law, its continuous past read as held", {Term::sampled, Term::sampled, Term::sampled, true}},
        {"the law, its input term on the rule", {Term::sampled, Term::sampled, Term::sampled, false, true}},
        {"the law, the windows' ends on means", {Term::sampled, Term::sampled, Term::sampled, false, false, true}},
        {"the law plus the jumps' first moment (not in the firmware)",
         {Term::sampled, Term::sampled, Term::sampled, false, false, false, true}},
    };
    return all;
}

double number(const char* text, const std::string& flag) {
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0') throw std::invalid_argument(flag + ": not a number: '" + text + "'");
    return value;
}

void write_terms(const std::string& path, const std::vector<pide::sim::budget::TermRow>& terms) {
    std::FILE* out = std::fopen(path.c_str(), "w");
    if (out == nullptr) throw std::runtime_error("cannot write " + path);
    std::fprintf(out, "t,U,S,O,I,S_now,O_now,I_now,S_mid,O_mid,I_mid\n");
    for (const auto& r : terms)
        std::fprintf(out, "%.10g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r.t_s, r.applied,
                     r.spatial, r.outlet, r.input, r.spatial_now, r.outlet_now, r.input_now, r.spatial_mid,
                     r.outlet_mid, r.input_mid);
    if (std::fclose(out) != 0) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        if (argc < 2)
            throw std::invalid_argument(
                "usage: state_law_budget CONFIG [--period T] [--sensors M] [--t-end S] [--plant-grid N] [--terms CSV] "
                "[--rows K]");
        pide::gains::Config config = pide::gains::load_config(argv[1]);
        double t_end_s = 30.0;
        std::optional<std::size_t> grid;
        std::string terms_path;
        std::size_t row_count = rows().size();
        for (int a = 2; a < argc; a += 2) {
            const std::string flag = argv[a];
            if (a + 1 >= argc) throw std::invalid_argument(flag + ": needs a value");
            if (flag == "--terms") {
                terms_path = argv[a + 1];
                continue;
            }
            const double value = number(argv[a + 1], flag);
            if (flag == "--period")
                config.period_s = value;
            else if (flag == "--sensors")
                config.sensor_count = static_cast<std::size_t>(value);
            else if (flag == "--t-end")
                t_end_s = value;
            else if (flag == "--plant-grid")
                grid = static_cast<std::size_t>(value);
            else if (flag == "--rows")
                row_count = static_cast<std::size_t>(value);
            else
                throw std::invalid_argument("unknown option '" + flag + "'");
        }
        std::printf("%s, T = %g, M = %zu\n\n| variant | m1 | input residual |\n|---|---|---|\n", argv[1],
                    config.period_s, config.sensor_count);
        for (const Row& row : rows()) {
            if (static_cast<std::size_t>(&row - &rows().front()) >= row_count) break;
            const bool first = &row == &rows().front();
            const pide::sim::budget::BudgetRun run =
                pide::sim::budget::run_budget(config, row.variant, t_end_s, grid, first && !terms_path.empty());
            std::printf("| %s | %.3g | %.3g |\n", row.label, run.m1, run.input_residual);
            if (first) {
                std::fprintf(stderr,
                             "the double copy of the law against the controller: %.3g of max |U| (plant grid %zu)\n",
                             run.copy_error, run.plant_grid);
                if (!terms_path.empty()) write_terms(terms_path, run.terms);
            }
            std::fflush(stdout);
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "state_law_budget: %s\n", e.what());
        return 1;
    }
}
