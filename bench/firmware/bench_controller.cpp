// Host benchmark of the controller step for the paper's case (i) at T = 0.001
// with 101 sensors (reconstruction R = 10), side by side in one run with
//   limit:             the step's own 8-lane kernel (pide::dot) over one
//                      contiguous array of the same number of taps: the cost of
//                      the multiply-adds alone, so step/limit is the overhead
//                      (sample copy, mirror refresh, two runs per ring, lane reduction,
//                      output stage); goal <= 1.3
//   serial_plain_dot:  a plain C loop with one accumulator over the same taps
//   naive:             modulo-indexed rings with the weights recomputed every step;
//   outlet:            pide::OutletController for the outlet-feedback case (i) at
//                      T = 0.001 (configs/paper_case_i_outlet.conf): its ns per tap
//                      over the state step's ns per tap; goal <= 1.1;
//   plain:             the same case with the plain state law (hold_midpoint = off,
//                      bench/firmware/case_i_plain.conf): the state step's ns per tap
//                      over the plain step's; goal <= 1.1;
//   exponential:       both controllers on the paper configurations as they are
//                      (the default history_sums = auto: exponential sums at T = 0.001): ns per step over the
//                      direct step's. The controller above and its baselines use
//                      history_sums = direct (dot products over every tap).
// Best of 41 interleaved rounds; prints `name = value unit` lines.
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <vector>

#include "pide/controller.hpp"
#include "pide/outlet_controller.hpp"
#include "pide/delay_quadrature.hpp"
#include "pide/dot_product.hpp"
#include "pide/quadrature.hpp"
#include "pide_bench_exponential_gains.hpp"
#include "pide_bench_gains.hpp"
#include "pide_bench_outlet_exponential_gains.hpp"
#include "pide_bench_outlet_gains.hpp"
#include "pide_bench_plain_gains.hpp"

namespace {

using Gains = pide_case_i::Gains;
using Controller = pide::Controller<Gains, float>;
constexpr std::size_t kSensors = Gains::sensor_count;
constexpr std::size_t kTaps = Controller::kTapCount;
constexpr std::size_t kSampleSets = 64;
using OutletController = pide::OutletController<pide_case_i_outlet::Gains, float>;
constexpr std::size_t kOutletTaps = OutletController::kTapCount;
using PlainController = pide::Controller<pide_case_i_plain::Gains, float>;
static_assert(!pide_case_i_plain::Gains::hold_midpoint && Gains::hold_midpoint);
using ExponentialController = pide::Controller<pide_case_i_exponential::Gains, float>;
using ExponentialOutletController = pide::OutletController<pide_case_i_outlet_exponential::Gains, float>;
static_assert(!Controller::kExponentialSums && !OutletController::kExponentialSums &&
              ExponentialController::kExponentialSums && ExponentialOutletController::kExponentialSums);

// Best of several rounds; the kernels are interleaved round by round so that
// a busy machine slows all of them alike.
struct Timing {
    double best_ns = 1e300;
    void add(double ns) { best_ns = ns < best_ns ? ns : best_ns; }
};

template <class F>
double ns_per_call(F&& f, std::size_t calls) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < calls; ++i) f(i);
    const auto stop = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::nano>(stop - start).count() / static_cast<double>(calls);
}

// Both dot products are opaque calls on data that changes between calls, so that
// no part of them can be hoisted out of the timing loop.
[[gnu::noipa]] float plain_dot(const float* a, const float* b, std::size_t n) {
    float s = 0.0f;
    for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
    return s;
}

[[gnu::noipa]] float unrolled_dot(const float* a, const float* b, std::size_t n) { return pide::dot(a, b, n); }

// The law written the straightforward way: per-sensor, outlet and input rings
// indexed modulo their length, every weight recomputed from the rule per tap.
class NaiveController {
public:
    NaiveController()
        : spatial_(pide::make_spatial_quadrature(Gains::quadrature, kSensors, Gains::reconstruction_factor,
                                                 Gains::period_s)),
          outlet_(pide::make_delay_quadrature(Gains::quadrature, Gains::state_delay_s, Gains::period_s)),
          input_(pide::make_delay_quadrature(Gains::quadrature, Gains::input_delay_s, Gains::period_s)),
          sensor_history_(kSensors * spatial_.history_rows, 0.0f),
          outlet_history_(outlet_.history_length, 0.0f),
          input_history_(input_.history_length, 0.0f) {}

    float step(const float* samples) {
        ++k_;
        const std::size_t rows = spatial_.history_rows;
        for (std::size_t j = 0; j < kSensors; ++j) sensor_history_[j * rows + k_ % rows] = samples[j];
        outlet_history_[k_ % outlet_history_.size()] = samples[kSensors - 1];
        const std::size_t intervals = (kSensors - 1) * Gains::reconstruction_factor;
        const double h = 1.0 / static_cast<double>(intervals);
        float a = 0.0f;
        for (std::size_t i = 0; i <= intervals; ++i) {
            const std::size_t j = i / Gains::reconstruction_factor;
            const std::size_t m = i % Gains::reconstruction_factor;
            const float w = static_cast<float>(h * pide::quadrature::rule_weight(Gains::quadrature, intervals, i));
            a += w * Gains::j1[i] * sensor_history_[j * rows + (k_ + rows - m) % rows];
        }
        const std::size_t n_out = outlet_history_.size();
        for (std::size_t l = 0; l < n_out; ++l) {
            const float c = static_cast<float>(
                pide::delay_coefficient(outlet_, Gains::period_s, 1.0 / Gains::state_delay_s, Gains::g1.data(), l));
            a += c * outlet_history_[(k_ + n_out - l) % n_out];
        }
        const std::size_t n_in = input_history_.size();
        for (std::size_t l = 1; l < n_in; ++l) {
            const float c =
                static_cast<float>(pide::delay_coefficient(input_, Gains::period_s, 1.0, Gains::j0.data(), l));
            a += c * input_history_[(k_ + n_in - l) % n_in];
        }
        const float c0 = static_cast<float>(pide::delay_coefficient(input_, Gains::period_s, 1.0, Gains::j0.data(), 0));
        const float u = a / (1.0f - c0);
        input_history_[k_ % n_in] = u;
        return u;
    }

private:
    pide::SpatialQuadrature spatial_;
    pide::DelayQuadrature outlet_, input_;
    std::vector<float> sensor_history_, outlet_history_, input_history_;
    std::size_t k_ = 0;
};

/// The best times of the rounds, one per kernel.
struct Timings {
    Timing step, limit, serial, slow, outlet_step, plain_step, exponential_step, exponential_outlet_step;
};

/// Prints the `name = value unit` lines of the timings and their ratios.
void print_results(const Timings& t) {
    const Timing &step = t.step, &limit = t.limit, &serial = t.serial, &slow = t.slow;
    const Timing &outlet_step = t.outlet_step, &plain_step = t.plain_step;
    const Timing &exponential_step = t.exponential_step, &exponential_outlet_step = t.exponential_outlet_step;
    const double step_ns = step.best_ns, limit_ns = limit.best_ns, serial_ns = serial.best_ns, naive_ns = slow.best_ns;
    const double outlet_ns = outlet_step.best_ns;
    const double step_per_tap = step_ns / static_cast<double>(kTaps);
    const double outlet_per_tap = outlet_ns / static_cast<double>(kOutletTaps);

    std::printf("controller_taps = %zu taps\n", kTaps);
    std::printf("controller_history_words = %zu words\n", Controller::kTapCount);
    std::printf("controller_history_storage_words = %zu words\n", Controller::kHistoryStorageWords);
    std::printf("controller_object_size = %zu bytes\n", sizeof(Controller));
    std::printf("controller_step = %.1f ns\n", step_ns);
    std::printf("limit_contiguous_dot = %.1f ns\n", limit_ns);
    std::printf("serial_plain_dot = %.1f ns\n", serial_ns);
    std::printf("naive_modulo_step = %.1f ns\n", naive_ns);
    std::printf("step_over_limit = %.3f ratio\n", step_ns / limit_ns);
    std::printf("step_over_serial_plain_dot = %.3f ratio\n", step_ns / serial_ns);
    std::printf("naive_over_step = %.1f ratio\n", naive_ns / step_ns);
    std::printf("outlet_taps = %zu taps\n", kOutletTaps);
    std::printf("outlet_controller_object_size = %zu bytes\n", sizeof(OutletController));
    std::printf("outlet_step = %.1f ns\n", outlet_ns);
    std::printf("controller_step_per_tap = %.4f ns/tap\n", step_per_tap);
    std::printf("outlet_step_per_tap = %.4f ns/tap\n", outlet_per_tap);
    std::printf("outlet_over_state_per_tap = %.3f ratio (goal <= 1.1)\n", outlet_per_tap / step_per_tap);
    const double plain_per_tap = plain_step.best_ns / static_cast<double>(PlainController::kTapCount);
    std::printf("plain_taps = %zu taps\n", PlainController::kTapCount);
    std::printf("plain_step = %.1f ns\n", plain_step.best_ns);
    std::printf("plain_step_per_tap = %.4f ns/tap\n", plain_per_tap);
    std::printf("state_over_plain_per_tap = %.3f ratio (goal <= 1.1)\n", step_per_tap / plain_per_tap);
    std::printf("exponential_step = %.1f ns\n", exponential_step.best_ns);
    std::printf("exponential_over_direct_step = %.3f ratio\n", exponential_step.best_ns / step_ns);
    std::printf("exponential_outlet_step = %.1f ns\n", exponential_outlet_step.best_ns);
    std::printf("exponential_over_direct_outlet_step = %.3f ratio\n", exponential_outlet_step.best_ns / outlet_ns);
}

}  // namespace

int main() {
    std::vector<std::array<float, kSensors>> samples(kSampleSets);
    for (std::size_t s = 0; s < kSampleSets; ++s)
        for (std::size_t j = 0; j < kSensors; ++j)
            samples[s][j] = 0.01f * static_cast<float>((s * 37 + j * 11) % 101) - 0.5f;
    std::vector<float> a(kTaps), b(kTaps);
    for (std::size_t i = 0; i < kTaps; ++i) {
        a[i] = 0.001f * static_cast<float>(i % 97);
        b[i] = 0.002f * static_cast<float>(i % 89) - 0.05f;
    }

    static Controller controller;
    static NaiveController naive;
    static OutletController outlet;
    static PlainController plain;
    static ExponentialController exponential;
    static ExponentialOutletController exponential_outlet;
    volatile float sink = 0.0f;
    const std::size_t calls = 5000;
    // Warm the rings past their length so that every split position occurs.
    for (std::size_t i = 0; i < 4000; ++i) sink = sink + controller.step(samples[i % kSampleSets]);
    for (std::size_t i = 0; i < 4000; ++i) sink = sink + plain.step(samples[i % kSampleSets]);
    for (std::size_t i = 0; i < 4000; ++i) sink = sink + exponential.step(samples[i % kSampleSets]);
    for (std::size_t i = 0; i < 2 * kOutletTaps; ++i) {
        sink = sink + outlet.step(samples[i % kSampleSets][kSensors - 1]);
        sink = sink + exponential_outlet.step(samples[i % kSampleSets][kSensors - 1]);
    }
    // Same work per call as the state step: its step costs kTaps / kOutletTaps outlet steps.
    const std::size_t outlet_calls = calls * kTaps / kOutletTaps;

    Timing step, limit, serial, slow, outlet_step, plain_step, exponential_step, exponential_outlet_step;
    for (int round = 0; round < 41; ++round) {
        step.add(ns_per_call([&](std::size_t i) { sink = sink + controller.step(samples[i % kSampleSets]); }, calls));
        limit.add(ns_per_call(
            [&](std::size_t i) {
                b[i % kTaps] = samples[i % kSampleSets][0];
                sink = sink + unrolled_dot(a.data(), b.data(), kTaps);
            },
            calls));
        serial.add(ns_per_call(
            [&](std::size_t i) {
                b[i % kTaps] = samples[i % kSampleSets][0];
                sink = sink + plain_dot(a.data(), b.data(), kTaps);
            },
            calls));
        plain_step.add(ns_per_call([&](std::size_t i) { sink = sink + plain.step(samples[i % kSampleSets]); }, calls));
        slow.add(
            ns_per_call([&](std::size_t i) { sink = sink + naive.step(samples[i % kSampleSets].data()); }, calls / 20));
        outlet_step.add(ns_per_call(
            [&](std::size_t i) { sink = sink + outlet.step(samples[i % kSampleSets][i % kSensors]); }, outlet_calls));
        exponential_step.add(
            ns_per_call([&](std::size_t i) { sink = sink + exponential.step(samples[i % kSampleSets]); }, calls));
        exponential_outlet_step.add(ns_per_call(
            [&](std::size_t i) { sink = sink + exponential_outlet.step(samples[i % kSampleSets][i % kSensors]); },
            calls));
    }
    print_results(
        Timings{step, limit, serial, slow, outlet_step, plain_step, exponential_step, exponential_outlet_step});
    return 0;
}
