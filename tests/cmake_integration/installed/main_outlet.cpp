// pide::OutletController on the installed package's generated outlet gains:
// the inputs of 40 steps over a fixed outlet sequence, one per line
// (main_outlet.c prints the same through the C interface).
#include <cstdio>

#include "outlet_gains.hpp"
#include "pide/outlet_controller.hpp"

namespace {
pide::OutletController<pide_outlet_consumer::Gains> controller;
}  // namespace

int main() {
    for (int k = 0; k < 40; ++k)
        std::printf("%a\n", static_cast<double>(controller.step(0.01f * static_cast<float>(k % 7))));
    std::printf("flags %u taps %zu\n", static_cast<unsigned>(controller.last_status().flags),
                decltype(controller)::kTapCount);
    return 0;
}
