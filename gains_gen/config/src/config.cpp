#include "pide/gains/config.hpp"

#include "pide/law_tables.hpp"
#include "pide/layout.hpp"
#include "text.hpp"

namespace pide::gains {

std::size_t Config::reconstruction_factor() const {
    if (feedback == pide::Feedback::outlet) return 1;
    return pide::layout::reconstruction_factor(sensor_count, period_s, reconstruction == Reconstruction::automatic);
}

bool Config::source_correction_active() const { return source_correction && reconstruction_factor() > 1; }

bool Config::hold_midpoint_active() const {
    return feedback == pide::Feedback::state && hold_midpoint != HoldMidpoint::off &&
           pide::hold_midpoint_fits(sensor_count, reconstruction_factor(), period_s, input_delay_s, state_delay_s);
}

ConfigError key_error(const Config& config, std::string_view key, std::string_view what) {
    if (const auto site = config.key_sites.find(key); site != config.key_sites.end())
        return ConfigError(text::key_message(config.source_path, site->second.line, key, site->second.value, what));
    return ConfigError(config.source_path + ": key " + text::quoted(key) + ": " + std::string(what));
}

pide::solver::Plant Config::plant() const {
    pide::solver::Plant plant;
    plant.c = c;
    plant.f = f;
    plant.input_delay_s = input_delay_s;
    plant.state_delay_s = state_delay_s;
    return plant;
}

}  // namespace pide::gains
