// What examples/ctypes/step_controller.py must print through the shared C
// interface: pide::Controller on the same gains, called directly on the same
// samples (0.01 ((j + k) % 7), rounded from double to float as ctypes does).
#include <cstdio>
#include <cstdlib>

#include "ctypes_plant_gains.hpp"
#include "pide/controller.hpp"

namespace {
pide::Controller<ctypes_plant::Gains> controller;
}  // namespace

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::atoi(argv[1]) : 20;
    float samples[ctypes_plant::sensor_count];
    for (int k = 0; k < steps; ++k) {
        for (std::size_t j = 0; j < ctypes_plant::sensor_count; ++j)
            samples[j] = static_cast<float>(0.01 * static_cast<double>((j + static_cast<std::size_t>(k)) % 7));
        std::printf("%.9g\n", static_cast<double>(controller.step(samples)));
    }
    std::printf("flags %u taps %zu\n", static_cast<unsigned>(controller.last_status().flags),
                decltype(controller)::kTapCount);
    return 0;
}
