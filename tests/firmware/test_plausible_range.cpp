// sensor_range and command_limit through gains_gen: headers generated from
// data/gains_plausible.conf (state feedback) and data/gains_plausible_outlet.conf
// (outlet feedback). A sample outside [-2, 2] must act exactly like a NaN:
// the controller's outputs equal those of a twin fed the channel's last good
// value instead (so the implausible value never reaches a history), and the
// step flags it. The command flag must rise exactly when |U| > 0.5 (no
// saturation and no output filter: the applied input is the command).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "gains_plausible.hpp"
#include "gains_plausible_outlet.hpp"
#include "pide/controller.hpp"
#include "pide/outlet_controller.hpp"

namespace {

using StateGains = gains_plausible::Gains;
using OutletGains = gains_plausible_outlet::Gains;
static_assert(StateGains::sensor_range_enabled && StateGains::sensor_range_lo == -2.0 &&
              StateGains::sensor_range_hi == 2.0);
static_assert(StateGains::command_limit_enabled && StateGains::command_limit == 0.5 && !StateGains::saturation_enabled);
static_assert(OutletGains::sensor_range_enabled && OutletGains::sensor_range_lo == -2.0 &&
              OutletGains::sensor_range_hi == 2.0 && OutletGains::command_limit == 0.5);

constexpr float kLimit = 0.5f;

/// A smooth travelling wave of amplitude 1.9, inside the range.
float wave(std::size_t j, std::size_t k) {
    return static_cast<float>(1.9 * std::sin(0.07 * static_cast<double>(k) - 0.9 * static_cast<double>(j)));
}

/// The value replacing a good sample at a faulty step: implausible, or NaN.
enum class Fault { implausible, nan };

float faulty(float implausible, Fault kind) {
    return kind == Fault::nan ? std::numeric_limits<float>::quiet_NaN() : implausible;
}

/// Implausible values and where they go: (step, channel, value); channel sensors-1 is the outlet.
struct Injection {
    std::size_t step;
    std::size_t channel;
    float value;
};

}  // namespace

TEST_CASE("sensor_range from gains_gen: a sample outside is a fault like NaN and never enters the history") {
    constexpr std::size_t kSensors = StateGains::sensor_count;
    const std::vector<Injection> injections{{20, 1, 2.5f},
                                            {40, 2, -1e30f},
                                            {41, 2, 3e38f},
                                            {60, kSensors - 1, 2.0002f},
                                            {61, kSensors - 1, -7.0f},
                                            {90, 0, std::numeric_limits<float>::infinity()},
                                            {120, kSensors - 1, 1e30f}};
    for (const Fault kind : {Fault::implausible, Fault::nan}) {
        pide::Controller<StateGains> controller;
        pide::Controller<StateGains> twin;  // fed the last good value of each faulty channel
        std::array<float, kSensors> last_good{};
        std::size_t flagged_commands = 0;
        for (std::size_t k = 0; k < 200; ++k) {
            std::array<float, kSensors> samples{}, held{};
            for (std::size_t j = 0; j < kSensors; ++j) samples[j] = held[j] = wave(j, k);
            if (k == 150) samples[3] = held[3] = 2.0f;  // the ends belong to the range
            if (k == 151) samples[3] = held[3] = -2.0f;
            bool sensor_fault = false, outlet_fault = false;
            for (const Injection& i : injections)
                if (i.step == k) {
                    samples[i.channel] = faulty(i.value, kind);
                    held[i.channel] = last_good[i.channel];
                    (i.channel + 1 == kSensors ? outlet_fault : sensor_fault) = true;
                }
            last_good = held;
            const float u = controller.step(samples);
            const float expected = twin.step(held);
            CAPTURE(k);
            CHECK(u == expected);  // bit for bit: the same histories
            const std::uint32_t flags = controller.last_status().flags;
            CHECK(((flags & pide::kSensorSampleBad) != 0) == sensor_fault);
            CHECK(((flags & pide::kOutletSampleBad) != 0) == outlet_fault);
            CHECK((twin.last_status().flags & (pide::kSensorSampleBad | pide::kOutletSampleBad)) == 0);
            CHECK(((flags & pide::kCommandOutOfRange) != 0) == (std::fabs(u) > kLimit));
            flagged_commands += (flags & pide::kCommandOutOfRange) != 0 ? 1 : 0;
        }
        CHECK(controller.last_status().total_bad_samples == injections.size());
        CHECK(flagged_commands > 0);    // the command passes the limit ...
        CHECK(flagged_commands < 200);  // ... and not always
    }
}

TEST_CASE("sensor_range from gains_gen: an implausible outlet sample in the outlet controller, and the command flag") {
    for (const Fault kind : {Fault::implausible, Fault::nan}) {
        pide::OutletController<OutletGains> controller;
        pide::OutletController<OutletGains> twin;
        float last_good = 0.0f;
        std::size_t flagged_commands = 0;
        for (std::size_t k = 0; k < 300; ++k) {
            const float y = wave(0, k);
            const bool fault = k == 30 || k == 31 || k == 100 || k == 200;
            const float sample = fault ? faulty(k == 100 ? -1e30f : 2.5f, kind) : y;
            const float held = fault ? last_good : y;
            last_good = held;
            const float u = controller.step(sample);
            CAPTURE(k);
            CHECK(u == twin.step(held));
            const std::uint32_t flags = controller.last_status().flags;
            CHECK(((flags & pide::kOutletSampleBad) != 0) == fault);
            CHECK(((flags & pide::kCommandOutOfRange) != 0) == (std::fabs(u) > kLimit));
            flagged_commands += (flags & pide::kCommandOutOfRange) != 0 ? 1 : 0;
        }
        CHECK(controller.last_status().total_bad_samples == 4);
        CHECK(flagged_commands > 0);
        CHECK(flagged_commands < 300);
    }
}
