#include "pide/sim/initial_state.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

namespace pide::sim {

InitialState complete_initial_state(const InitialState& given, double d1_s, double d2_s) {
    constexpr double pi = std::numbers::pi;
    InitialState state = given;
    if (!state.u0) state.u0 = [](double x) { return std::sin(2.0 * pi * x); };
    if (!state.input_history)
        state.input_history = [d1_s](double tau) { return 0.02 * std::sin(pi * (1.0 + tau / d1_s)); };
    if (!state.outlet_history)
        state.outlet_history = [d2_s](double tau) { return std::cos(1.5 * pi * (1.0 + tau / d2_s)); };
    return state;
}

namespace {

// Piecewise-linear function through random values at s = origin + k step, k = 0..count-1.
std::function<double(double)> random_polyline(std::mt19937_64& engine, double origin, double length, double step) {
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const auto count = static_cast<std::size_t>(std::ceil(length / step)) + 2;
    auto values = std::make_shared<std::vector<double>>(count);
    for (double& v : *values) v = uniform(engine);
    return [values, origin, step](double s) {
        const double position = std::fmax(0.0, (s - origin) / step);
        auto k = static_cast<std::size_t>(position);
        if (k + 1 >= values->size()) return values->back();
        const double w = position - static_cast<double>(k);
        return (1.0 - w) * (*values)[k] + w * (*values)[k + 1];
    };
}

}  // namespace

InitialState random_initial_state(std::uint64_t seed, double resolution_s, double d1_s, double d2_s) {
    std::mt19937_64 engine(seed);
    InitialState state;
    state.u0 = random_polyline(engine, 0.0, 1.0, resolution_s);
    // Histories extend a little past the delay so a controller assuming a longer delay reads data too.
    state.input_history = random_polyline(engine, -2.0 * d1_s - 1.0, 2.0 * d1_s + 1.0, resolution_s);
    state.outlet_history = random_polyline(engine, -2.0 * d2_s - 1.0, 2.0 * d2_s + 1.0, resolution_s);
    return state;
}

}  // namespace pide::sim
