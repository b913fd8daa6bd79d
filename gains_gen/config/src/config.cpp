#include "pide/gains/config.hpp"

#include "pide/layout.hpp"

namespace pide::gains {

std::size_t Config::reconstruction_factor() const {
    return pide::layout::reconstruction_factor(sensor_count, period_s, reconstruction == Reconstruction::automatic);
}

bool Config::source_correction_active() const { return source_correction && reconstruction_factor() > 1; }

pide::kernels::Plant Config::plant() const {
    pide::kernels::Plant plant;
    plant.c = c;
    plant.f = f;
    plant.input_delay_s = input_delay_s;
    plant.state_delay_s = state_delay_s;
    return plant;
}

}  // namespace pide::gains
