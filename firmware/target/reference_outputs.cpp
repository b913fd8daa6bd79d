// Host tool of the cross build: runs the law in double (pide::Controller<Gains,
// double>, the same tables and code path as the target) over the example's
// sample sequence and writes a header with the expected outputs, through a
// temporary file renamed into place. Built with PIDE_EXAMPLE_OUTLET, it runs
// pide::OutletController<Gains, double> of the outlet example's header on the
// outlet samples instead.
//     pide_example_reference <output.hpp>
#include <array>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sample_sequence.hpp"
#ifdef PIDE_EXAMPLE_OUTLET
#include "pide/outlet_controller.hpp"
#include "pide_example_outlet_gains.hpp"
#else
#include "pide/controller.hpp"
#include "pide_example_gains.hpp"
#endif

namespace {
#ifdef PIDE_EXAMPLE_OUTLET
using Gains = PIDE_EXAMPLE_OUTLET_NAMESPACE::Gains;
using Controller = pide::OutletController<Gains, double>;
double step(Controller& controller, std::size_t k) { return controller.step(pide_example::outlet_sample<double>(k)); }
#else
using Gains = PIDE_EXAMPLE_NAMESPACE::Gains;
using Controller = pide::Controller<Gains, double>;
double step(Controller& controller, std::size_t k) {
    const std::size_t steps_per_gap =
        static_cast<std::size_t>(1.0 / ((Gains::sensor_count - 1) * Gains::period_s) + 0.5);
    std::array<double, Gains::sensor_count> samples{};
    for (std::size_t j = 0; j < Gains::sensor_count; ++j)
        samples[j] = pide_example::sample<double>(j, k, Gains::sensor_count, steps_per_gap);
    return controller.step(samples);
}
#endif
}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <output.hpp>\n", argv[0]);
        return 2;
    }
    static Controller controller;
    std::vector<double> outputs;
    std::size_t safe_steps = 0;
    for (std::size_t k = 0; k < pide_example::kSteps; ++k) {
        outputs.push_back(step(controller, k));
        safe_steps += (controller.last_status().flags & pide::kSafeOutput) != 0 ? 1 : 0;
    }
    const std::string path = argv[1];
    const std::string temporary = path + ".tmp";
    std::FILE* out = std::fopen(temporary.c_str(), "w");
    if (!out) {
        std::fprintf(stderr, "pide_example_reference: cannot write '%s'\n", temporary.c_str());
        return 1;
    }
    std::fprintf(out,
                 "// Expected outputs of the target example, computed in double on the host by\n"
                 "// pide_example_reference. Generated at build time; do not edit.\n#pragma once\n\n"
                 "#include <cstddef>\n\nnamespace pide_example {\n");
    std::fprintf(out, "inline constexpr std::size_t kExpectedSafeSteps = %zu;\n", safe_steps);
    std::fprintf(out, "inline constexpr float kExpected[%zu] = {\n", outputs.size());
    for (std::size_t k = 0; k < outputs.size(); ++k) std::fprintf(out, "    %.9ef,\n", outputs[k]);
    std::fprintf(out, "};\n}  // namespace pide_example\n");
    if (std::fclose(out) != 0 || std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::fprintf(stderr, "pide_example_reference: cannot write '%s'\n", path.c_str());
        std::remove(temporary.c_str());
        return 1;
    }
    return 0;
}
