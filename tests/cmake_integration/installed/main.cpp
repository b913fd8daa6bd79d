// pide::Controller on the installed package's generated gains: the inputs of
// 20 steps over a fixed sample sequence, one per line (main.c prints the same
// through the C interface).
#include <array>
#include <cstdio>

#include "pide/controller.hpp"
#include "plant_gains.hpp"

namespace {
pide::Controller<pide_consumer::Gains> controller;
}  // namespace

int main() {
    std::array<float, pide_consumer::sensor_count> samples{};
    for (int k = 0; k < 20; ++k) {
        for (std::size_t j = 0; j < samples.size(); ++j) samples[j] = 0.01f * static_cast<float>((j + k) % 7);
        std::printf("%a\n", static_cast<double>(controller.step(samples)));
    }
    std::printf("flags %u taps %zu\n", static_cast<unsigned>(controller.last_status().flags),
                decltype(controller)::kTapCount);
    return 0;
}
