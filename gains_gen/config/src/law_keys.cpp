// The controller's keys: its period, feedback (the sensors along the plant, or
// the outlet alone), quadrature, scalar, reconstruction, hold and history sums.
#include <iterator>

#include "key_producers.hpp"
#include "namespace_name.hpp"
#include "pide/gains/number_format.hpp"
#include "pide/gains/observer_grid.hpp"
#include "pide/layout.hpp"

namespace pide::gains {

namespace {

/// pide::layout::delay_grid(D, T) has a lag besides 0 only for D/T above about
/// layout::kWholeTolerance = 1e-9; below it the controller's history of that delay
/// has no lag (pide::Controller rejects an input history without one, and an outlet
/// history without one would drop the state-delay integral).
void check_history_lag(const KeyReader& delay, double delay_s, double period_s, const char* history) {
    const double ratio = delay_s / period_s;
    if (ratio >= 1.0 || pide::layout::delay_grid(delay_s, period_s).node_count >= 2) return;
    const std::string name(delay.name());
    delay.fail(name + " = " + three_significant(ratio) +
               " periods is within pide::layout's whole-number tolerance (1e-9) of 0: the controller's " + history +
               " would have no lag but 0; use a longer " + name + " or a shorter period");
}

/// Outlet feedback measures the outlet alone: the keys of the sensors along the plant
/// and of the law on them are refused (not ignored).
void refuse_sensor_keys(const KeyReader& feedback) {
    const ConfigEntries& file = feedback.file();
    const std::string outlet = "feedback = outlet (line " + std::to_string(feedback.entry().line) + ")";
    if (file.has("sensors"))
        file.fail(file.at("sensors"), outlet +
                                          " measures the outlet y = u(1, t) alone, so the controller has no sensors "
                                          "along the plant: remove 'sensors' or set feedback = state");
    for (const char* key : {"reconstruction", "source_correction"})
        if (file.has(key))
            file.fail(file.at(key), outlet +
                                        " has no sensors along the plant: the transport reconstruction between them "
                                        "and its source-term correction do not exist; remove '" +
                                        std::string(key) + "' or set feedback = state");
    if (file.has("hold_midpoint"))
        file.fail(file.at("hold_midpoint"), outlet +
                                                " derives its filters from a discrete model of the held loop; "
                                                "hold_midpoint applies to the state-feedback law only: remove it or "
                                                "set feedback = state");
}

/// A key that only `mode` reads ("feedback = outlet"), set without it; `what` says what it is.
[[noreturn]] void refuse_outside(const KeyReader& key, const std::string& mode, const std::string& what) {
    key.fail("applies to " + mode + " only" + what + "; remove it or set " + mode);
}

/// hold_midpoint = on needs every jump of the held input on a sample.
void check_hold_midpoint_fits(const KeyReader& key, const Config& config) {
    if (config.hold_midpoint != HoldMidpoint::on || config.hold_midpoint_active()) return;
    const double t = config.period_s;
    const std::string periods = "D1/T = " + three_significant(config.input_delay_s / t) +
                                ", D2/T = " + three_significant(config.state_delay_s / t) + ", dy/T = " +
                                three_significant(1.0 / (static_cast<double>(config.sensor_count - 1) * t));
    key.fail(
        "needs D1, D2 (at least 2 periods) and the sensor spacing dy = 1/(sensors - 1) "
        "whole multiples of the period, with reconstruction on when dy > T (here " +
        periods + "); use hold_midpoint = auto or off, or such a period");
}

}  // namespace

void produce_period(const KeyReader& key, Config& config) {
    config.period_s = key.positive_number();
    check_history_lag(KeyReader(key.file(), "D1"), config.input_delay_s, config.period_s, "input history");
    check_history_lag(KeyReader(key.file(), "D2"), config.state_delay_s, config.period_s, "outlet history");
}

/// feedback = state | outlet. Outlet feedback refuses the keys of the sensors, and its
/// period must fit the observer grid (pide/gains/observer_grid.hpp).
void produce_feedback(const KeyReader& key, Config& config) {
    config.feedback = key.choice<pide::Feedback, 2>(
        {{{"state", pide::Feedback::state}, {"outlet", pide::Feedback::outlet}}}, pide::Feedback::state);
    if (config.feedback == pide::Feedback::state) return;
    refuse_sensor_keys(key);
    const std::string problem = observer_grid_problem(config.period_s, config.input_delay_s, config.state_delay_s);
    if (!problem.empty()) key.file().fail(key.file().at("period"), problem);
}

void produce_filter_tolerance(const KeyReader& key, Config& config) {
    if (!key.set()) return;
    if (config.feedback == pide::Feedback::state)
        refuse_outside(key, "feedback = outlet", " (the cut of its two filters)");
    config.filter_tolerance = key.number();
    if (!(config.filter_tolerance >= 0.0 && config.filter_tolerance < 1.0)) key.fail("must be >= 0 and < 1");
}

void produce_sensors(const KeyReader& key, Config& config) {
    config.sensor_count = config.feedback == pide::Feedback::outlet ? 1 : key.integer_at_least(3);
}

void produce_quadrature(const KeyReader& key, Config& config) {
    std::array<std::pair<std::string_view, pide::Quadrature>, std::size(pide::kQuadratures)> rules;
    for (std::size_t i = 0; i < rules.size(); ++i)
        rules[i] = {pide::quadrature_name(pide::kQuadratures[i]), pide::kQuadratures[i]};
    config.quadrature = key.choice(rules, pide::Quadrature::simpson_alt);
}

void produce_scalar(const KeyReader& key, Config& config) {
    config.scalar_is_double = key.choice<bool, 2>({{{"float", false}, {"double", true}}}, false);
}

void produce_reconstruction(const KeyReader& key, Config& config) {
    config.reconstruction = key.choice<Reconstruction, 2>(
        {{{"auto", Reconstruction::automatic}, {"off", Reconstruction::off}}}, Reconstruction::automatic);
}

void produce_source_correction(const KeyReader& key, Config& config) {
    config.source_correction = key.choice<bool, 2>({{{"on", true}, {"off", false}}}, true);
}

void produce_hold_midpoint(const KeyReader& key, Config& config) {
    config.hold_midpoint = key.choice<HoldMidpoint, 3>(
        {{{"auto", HoldMidpoint::automatic}, {"on", HoldMidpoint::on}, {"off", HoldMidpoint::off}}},
        HoldMidpoint::automatic);
    check_hold_midpoint_fits(key, config);
}

void produce_namespace(const KeyReader& key, Config& config) {
    if (!key.set()) return;
    config.name_space = key.entry().value;
    if (const std::string problem = namespace_problem(config.name_space); !problem.empty()) key.fail(problem);
}

void produce_history_sums(const KeyReader& key, Config& config) {
    config.history_sums = key.choice<HistorySumsSetting, 3>({{{"auto", HistorySumsSetting::automatic},
                                                              {"exponential", HistorySumsSetting::exponential},
                                                              {"direct", HistorySumsSetting::direct}}},
                                                            HistorySumsSetting::automatic);
}

void produce_history_tolerance(const KeyReader& key, Config& config) {
    if (!key.set()) return;
    if (config.history_sums == HistorySumsSetting::direct)
        refuse_outside(key, "history_sums = auto or exponential", "");
    config.history_tolerance = key.number();
    if (!(*config.history_tolerance > 0.0 && *config.history_tolerance < 1e-2)) key.fail("must be > 0 and < 0.01");
}

}  // namespace pide::gains
