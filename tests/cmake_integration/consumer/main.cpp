// The consumer's firmware: pide::Controller on the generated gains, stepped
// from a constant state; prints the table sizes and the inputs it applied.
#include <array>
#include <cmath>
#include <cstdio>

#include "consumer_gains.hpp"
#include "pide/controller.hpp"

namespace {
pide::Controller<pide_consumer::Gains> controller;
}  // namespace

int main() {
    std::array<float, pide_consumer::sensor_count> samples{};
    samples.fill(0.01f);
    float input = 0.0f;
    for (int k = 0; k < 10; ++k) input = controller.step(samples);
    std::printf("consumer: sensors %zu, taps %zu + %zu + %zu, input after 10 steps %.6g\n", pide_consumer::sensor_count,
                pide_consumer::spatial_node_count, pide_consumer::outlet_lag_count, pide_consumer::input_lag_count,
                static_cast<double>(input));
    return std::isfinite(input) ? 0 : 1;
}
