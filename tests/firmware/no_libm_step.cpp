// No libm in the step: with every <cmath> name poisoned (poison_libm.hpp)
// before the firmware and the generated gains headers are read, both
// controllers are instantiated on a generated header and their step, reset
// and preload are compiled. Built as part of firmware_header_check: a libm
// call anywhere in the firmware headers fails the build.
#include "poison_libm.hpp"

#include <cstddef>

#include "gains_no_heap.hpp"
#include "gains_plausible_outlet.hpp"
#include "pide/controller.hpp"
#include "pide/outlet_controller.hpp"

namespace {

template <class Scalar>
Scalar zero_at_lag(std::size_t) {
    return Scalar(0);
}

}  // namespace

float no_libm_state_step(pide::Controller<gains_no_heap::Gains>& controller, const float* samples) {
    controller.preload(zero_at_lag<float>, zero_at_lag<float>);
    const float u = controller.step(samples);
    controller.reset();
    return u + static_cast<float>(controller.last_status().flags);
}

float no_libm_outlet_step(pide::OutletController<gains_plausible_outlet::Gains>& controller, float outlet_sample) {
    controller.preload(zero_at_lag<float>, zero_at_lag<float>);
    const float u = controller.step(outlet_sample);
    controller.reset();
    return u + static_cast<float>(controller.last_status().flags);
}
