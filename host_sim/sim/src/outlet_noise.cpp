#include "pide/sim/outlet_noise.hpp"

#include "pide/gains/number_format.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace pide::sim {

GaussianNoise::GaussianNoise(const OutletNoise& noise) : sigma_(noise.sigma), engine_(noise.seed) {
    if (!(noise.sigma >= 0.0) || !(noise.sigma <= kMaxNoiseSigma))
        throw std::invalid_argument("outlet noise: sigma must be a number in [0, " +
                                    pide::gains::shortest_decimal(kMaxNoiseSigma) + "], got " +
                                    pide::gains::shortest_decimal(noise.sigma));
}

double GaussianNoise::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double GaussianNoise::next_standard() {
    if (has_spare_) {
        has_spare_ = false;
        return spare_;
    }
    const double a = uniform();
    const double b = uniform();
    const double r = std::sqrt(-2.0 * std::log(1.0 - a));
    const double angle = 2.0 * std::numbers::pi * b;
    spare_ = r * std::sin(angle);
    has_spare_ = true;
    return r * std::cos(angle);
}

double GaussianNoise::add_to(double sample) { return sigma_ == 0.0 ? sample : sample + sigma_ * next_standard(); }

}  // namespace pide::sim
