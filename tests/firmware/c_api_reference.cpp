// The C++ controller on the gains of c_api_program.c, called directly: what
// the generated C interface (plant.h) must reproduce bit for bit.
// PIDE_REFERENCE_GAINS_HEADER names the gains header, PIDE_REFERENCE_NAMESPACE
// its namespace, PIDE_REFERENCE_OUTLET (0 or 1) the feedback kind.
#include "c_api_reference.h"

#include <array>

#include PIDE_REFERENCE_GAINS_HEADER
#if PIDE_REFERENCE_OUTLET
#include "pide/outlet_controller.hpp"
#else
#include "pide/controller.hpp"
#endif

namespace {
#if PIDE_REFERENCE_OUTLET
using Controller = pide::OutletController<PIDE_REFERENCE_NAMESPACE::Gains>;
constexpr std::size_t kSensorCount = 1;
#else
using Controller = pide::Controller<PIDE_REFERENCE_NAMESPACE::Gains>;
constexpr std::size_t kSensorCount = Controller::kSensorCount;
#endif
std::array<Controller, 2> controllers;
}  // namespace

size_t reference_constant(int which) {
    switch (which) {
    case 0: return kSensorCount;
    case 1: return Controller::kShape.spatial_tap_count();
    case 2: return Controller::kOutletTapCount;
    case 3: return Controller::kInputTapCount;
    case 4: return Controller::kTapCount;
    default: return 0;
    }
}

void reference_reset(int instance) { controllers[static_cast<std::size_t>(instance)].reset(); }

void reference_set_fault_policy(int instance, uint32_t max_bad_outlet_steps, float safe_output) {
    controllers[static_cast<std::size_t>(instance)].set_fault_policy({max_bad_outlet_steps, safe_output});
}

float reference_step(int instance, const float* samples) {
#if PIDE_REFERENCE_OUTLET
    return controllers[static_cast<std::size_t>(instance)].step(samples[0]);
#else
    return controllers[static_cast<std::size_t>(instance)].step(samples);
#endif
}

void reference_preload(int instance, const float* input_past, size_t input_count, const float* outlet_past,
                       size_t outlet_count) {
    Controller& c = controllers[static_cast<std::size_t>(instance)];
    c.reset();
    c.preload([&](std::size_t lag) { return lag <= input_count ? input_past[lag - 1] : 0.0f; },
              [&](std::size_t lag) { return lag <= outlet_count ? outlet_past[lag - 1] : 0.0f; });
}

void reference_status(int instance, uint32_t out[5]) {
    const pide::StepStatus& s = controllers[static_cast<std::size_t>(instance)].last_status();
    out[0] = s.flags;
    out[1] = s.bad_samples;
    out[2] = s.consecutive_bad_outlet;
    out[3] = s.total_bad_samples;
    out[4] = s.total_safe_steps;
}
