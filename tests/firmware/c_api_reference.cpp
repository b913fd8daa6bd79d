// pide::Controller on the paper's case (i) gains, called directly: what the
// generated C interface (case_i.h) must reproduce bit for bit.
#include "c_api_reference.h"

#include "pide/controller.hpp"
#include "pide_test_case_i.hpp"

namespace {
using Controller = pide::Controller<pide_case_i::Gains>;
Controller controller;
}  // namespace

size_t reference_constant(int which) {
    switch (which) {
        case 0: return Controller::kSensorCount;
        case 1: return Controller::kSpatialTapCount;
        case 2: return Controller::kOutletTapCount;
        case 3: return Controller::kInputTapCount;
        case 4: return Controller::kTapCount;
        default: return 0;
    }
}

void reference_reset(void) { controller.reset(); }

void reference_set_fault_policy(uint32_t max_bad_outlet_steps, float safe_output) {
    controller.set_fault_policy({max_bad_outlet_steps, safe_output});
}

float reference_step(const float* samples) { return controller.step(samples); }

void reference_status(uint32_t out[5]) {
    const pide::StepStatus& s = controller.last_status();
    out[0] = s.flags;
    out[1] = s.bad_samples;
    out[2] = s.consecutive_bad_outlet;
    out[3] = s.total_bad_samples;
    out[4] = s.total_safe_steps;
}
