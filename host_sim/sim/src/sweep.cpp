#include "pide/sim/sweep.hpp"

#include "pide/sim/loop_setup.hpp"
#include "pide/sim/verify.hpp"

#include <stdexcept>
#include <string>

namespace pide::sim {

SweepResult sweep(const pide::gains::Config& config, const SweepSettings& settings) {
    if (settings.d1_offsets_s.empty() || settings.d2_offsets_s.empty())
        throw std::invalid_argument("sweep: the offset lists must not be empty");
    std::vector<double> periods = settings.periods_s;
    if (periods.empty()) periods.push_back(config.period_s);
    SweepResult result;
    for (double period : periods) {
        pide::gains::Config at_period = config;
        at_period.period_s = period;
        const pide::RuntimeParameters parameters = runtime_parameters(at_period);
        for (double e1 : settings.d1_offsets_s) {
            for (double e2 : settings.d2_offsets_s) {
                VerifySettings verify_settings;
                verify_settings.horizon_s = settings.t_end_s;
                verify_settings.seed = settings.seed;
                verify_settings.d1_true_s = config.input_delay_s + e1;
                verify_settings.d2_true_s = config.state_delay_s + e2;
                if (!(*verify_settings.d1_true_s > 0.0) || !(*verify_settings.d2_true_s > 0.0))
                    throw std::invalid_argument("sweep: offsets d1 = " + std::to_string(e1) +
                                                ", d2 = " + std::to_string(e2) + " make a true delay <= 0");
                const VerifyResult point = verify(at_period, parameters, verify_settings);
                result.points.push_back({period, e1, e2, point.growth_per_unit_time, point.verdict});
                result.saturation_removed = result.saturation_removed || point.saturation_removed;
            }
        }
    }
    return result;
}

}  // namespace pide::sim
