// The keys pide::Controller stores as its Scalar (the header's `scalar`): the
// output filter's gain, the saturation limits, the sensor range and the command
// limit. Each must be finite at that scalar and 0 or a normal number of it.
#include <cmath>
#include <limits>

#include "key_producers.hpp"
#include "pide/gains/number_format.hpp"

namespace pide::gains {

namespace {

/// The header's scalar, for the settings pide::Controller stores as its Scalar.
struct ScalarRange {
    std::string name;        ///< "float" or "double"
    double largest;          ///< largest finite magnitude
    double smallest_normal;  ///< smallest normal magnitude
    std::string largest_text, smallest_text;
};

template <typename Scalar>
ScalarRange range_of(const char* name) {
    return {name, static_cast<double>(std::numeric_limits<Scalar>::max()),
            static_cast<double>(std::numeric_limits<Scalar>::min()),
            shortest_decimal(std::numeric_limits<Scalar>::max()), shortest_decimal(std::numeric_limits<Scalar>::min())};
}

ScalarRange scalar_range(const Config& config) {
    return config.scalar_is_double ? range_of<double>("double") : range_of<float>("float");
}

/// "the header's scalar (line 7)" or "the header's scalar (the default)".
std::string scalar_site(const ConfigEntries& file) {
    return "the header's scalar (" +
           (file.has("scalar") ? "line " + std::to_string(file.at("scalar").line) : "the default") + ")";
}

/// A saturation limit, sensor_range end or command_limit as the controller stores it
/// (static_cast<Scalar>): finite at the scalar, and 0 or of at least the smallest normal
/// magnitude (-4e-46 would be -0 as a float, clipping every input to 0). `name` is the
/// number's name in the message, `stored` what the controller stores.
void check_limit(const KeyReader& key, const char* name, double limit, const ScalarRange& range, const char* stored) {
    const std::string what = std::string(name) + " = " + shortest_decimal(limit);
    if (std::fabs(limit) > range.largest)
        key.fail(what + " is out of the range of " + range.name + " (magnitudes up to " + range.largest_text + "), " +
                 scalar_site(key.file()) + ": pide::Controller stores " + stored + " as its Scalar");
    if (limit != 0.0 && std::fabs(limit) < range.smallest_normal)
        key.fail(what + " is below the smallest normal " + range.name + " (" + range.smallest_text + "), " +
                 scalar_site(key.file()) + ": it would be stored as 0 or a subnormal (pide::Controller stores " +
                 stored + " as its Scalar); use 0 or a value of larger magnitude");
}

/// 'lo, hi' with lo <= 0 <= hi, both ends stored at the scalar; why_zero(lo, hi) says
/// why the range must contain 0.
template <typename WhyZero>
std::pair<double, double> range_with_zero(const KeyReader& key, const Config& config, const char* stored,
                                          WhyZero why_zero) {
    const auto [lo, hi] = key.ordered_pair();
    if (lo > 0.0 || hi < 0.0) key.fail("the range must contain 0 (lo <= 0 <= hi): " + why_zero(lo, hi));
    const ScalarRange range = scalar_range(config);
    check_limit(key, "lo", lo, range, stored);
    check_limit(key, "hi", hi, range, stored);
    return {lo, hi};
}

}  // namespace

/// tau >= 0; the output filter's gain T/(tau + T), which pide::OutputStage stores as
/// Scalar, must be a normal scalar: below, the filtered input never moves.
void produce_output_filter_tau(const KeyReader& key, Config& config) {
    if (!key.set()) return;
    const double tau = config.output_filter_tau_s = key.number();
    if (tau < 0.0) key.fail("must be >= 0");
    if (tau == 0.0) return;
    const double gain = config.period_s / (tau + config.period_s);
    const ScalarRange range = scalar_range(config);
    if (!(gain >= range.smallest_normal))
        key.fail("the filter gain T/(tau + T) = " + shortest_decimal(gain) + " is below the smallest normal " +
                 range.name + " (" + range.smallest_text + "), " + scalar_site(key.file()) +
                 ": the filtered input would never move");
}

/// The loop rests at U = 0 (u = 0 is the equilibrium the gains stabilize, and the
/// input history starts at 0): a range without 0 would clip the input at rest.
void produce_saturation(const KeyReader& key, Config& config) {
    if (!key.set()) return;
    config.saturation = range_with_zero(key, config, "the limits", [](double lo, double hi) {
        return "the loop rests at U = 0, which this range would clip to " + shortest_decimal(lo > 0.0 ? lo : hi);
    });
}

/// The plausible samples [lo, hi]: a sample outside is a fault like NaN (held, flagged,
/// never stored). It must contain 0, the plant's rest (u = 0 is the equilibrium the law
/// drives the samples to).
void produce_sensor_range(const KeyReader& key, Config& config) {
    if (!key.set()) return;
    config.sensor_range = range_with_zero(key, config, "the range", [](double, double) {
        return std::string("the samples of the plant at rest are 0, which this range would treat as faults");
    });
}

/// B > 0: the step flags a command |U_cmd| > B (kCommandOutOfRange), stored at the header's scalar.
void produce_command_limit(const KeyReader& key, Config& config) {
    if (!key.set()) return;
    const double limit = key.number();
    if (!(limit > 0.0)) key.fail("must be > 0 (the flag rises when |U_cmd| > command_limit)");
    check_limit(key, "command_limit", limit, scalar_range(config), "the bound");
    config.command_limit = limit;
}

}  // namespace pide::gains
