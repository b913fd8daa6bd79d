// pide/sim/outlet_noise.hpp - Gaussian measurement noise on the outlet sample.
//
//     y_k = u(1, t_k) + sigma z_k,   z_k ~ N(0, 1) independent
//
// z comes from std::mt19937_64 (seeded with `seed`, fully specified by the
// standard) through the Box-Muller transform written here, so a seed gives the
// same sequence with every standard library (std::normal_distribution's
// algorithm is unspecified):
//
//     a, b = 53-bit uniforms in [0, 1) from two engine draws,  r = sqrt(-2 ln(1 - a))
//     z_{2m} = r cos(2 pi b),  z_{2m+1} = r sin(2 pi b)
//
// sigma = 0 adds nothing (the samples stay bitwise the same).
#pragma once

#include <cstdint>
#include <random>

namespace pide::sim {

struct OutletNoise {
    double sigma = 0.0;      ///< standard deviation, in the units of u; 0: none
    std::uint64_t seed = 1;  ///< of the engine
};

/// Largest sigma accepted (|u| of the paper's runs is below 10).
inline constexpr double kMaxNoiseSigma = 1e3;

class GaussianNoise {
public:
    /// Throws std::invalid_argument unless 0 <= sigma <= kMaxNoiseSigma (finite).
    explicit GaussianNoise(const OutletNoise& noise);

    /// The next standard normal value z (not scaled).
    double next_standard();
    /// sample + sigma z (sample itself when sigma = 0).
    double add_to(double sample);
    double sigma() const { return sigma_; }

private:
    double uniform();

    double sigma_;
    std::mt19937_64 engine_;
    double spare_ = 0.0;
    bool has_spare_ = false;
};

}  // namespace pide::sim
