#include "pide/gains/config_keys.hpp"

#include <array>

#include "key_producers.hpp"

namespace pide::gains {

namespace {

// Each key's doc is the value and default cells of its row in docs/reference.md
// (tests/gains_gen/test_config_keys.cpp compares them).
constexpr ConfigKey kConfigKeys[] = {
    {"c", produce_c, {"expression in `x`: c(x) on [0, 1]", "required (or `c_table`)"}},
    {"c_table", produce_c_table, {"CSV file with rows `x,c` (see below)", "instead of `c`"}},
    {"f", produce_f, {"expression in `x`, `y`: f(x, y) on 0 <= x <= y <= 1", "required (or `f_table`)"}},
    {"f_table", produce_f_table, {"CSV matrix file (see below)", "instead of `f`"}},
    {"D1", produce_d1, {"input delay [s], > 0 and not within 1e-9 periods of 0", "required"}},
    {"D2", produce_d2, {"state delay [s], the same bounds", "required"}},
    {"period", produce_period, {"controller sample period T [s], > 0", "required"}},
    {"feedback",
     produce_feedback,
     {"`state` (the sensors) or `outlet` (the outlet y = u(1, t) alone: an observer folded into two FIR filters k_y, "
      "k_u for `pide::OutletController`); `outlet` needs 1/T, D1/T, D2/T whole numbers with 2 <= 1/T <= 4096 (else "
      "refused, naming the nearest usable periods) and refuses `sensors`, `reconstruction`, `source_correction`, "
      "`hold_midpoint`",
      "`state`"}},
    {"filter_tolerance",
     produce_filter_tolerance,
     {"`outlet` only: dropped tail of each filter past its bulk (1 + D2 and 2 + D1 + T; k_y weighs the outlet sample "
      "with half the held input's jump taken out, which the controller forms), sum of the dropped over the kept "
      "absolute taps, 0 <= tol < 1",
      "`1e-4`"}},
    {"sensors",
     produce_sensors,
     {"M equally spaced point sensors on [0, 1], ends included, >= 3 (refused with `feedback = outlet`)",
      "required for `feedback = state`"}},
    {"grid",
     produce_grid,
     {"solver grid N, 4 ... 10240 (memory about 16 N^2 bytes)",
      "automatic: Richardson error estimate below `tolerance`"}},
    {"max_grid", produce_max_grid, {"cap of the automatic grid, 8 ... 10240", "`1280`"}},
    {"tolerance", produce_tolerance, {"relative table error of the automatic grid, 0 < tol < 1", "`1e-5`"}},
    {"quadrature", produce_quadrature, {"`simpson_alt`, `simpson` or `trapezoid`", "`simpson_alt`"}},
    {"scalar", produce_scalar, {"`float` or `double`: element type of the tables", "`float`"}},
    {"reconstruction",
     produce_reconstruction,
     {"`auto` (transport reconstruction when period < sensor spacing) or `off`", "`auto`"}},
    {"source_correction",
     produce_source_correction,
     {"`on` or `off`: source-term correction of the reconstruction", "`on`"}},
    {"hold_midpoint",
     produce_hold_midpoint,
     {"`auto`, `on` or `off`: the state-feedback law's spatial and outlet terms on the state at the middle of the "
      "hold, t_k + T/2, the samples read as the means at the held input's jumps ([numerics.md](numerics.md) section "
      "8); it needs D1, D2 (at least 2 T) and the sensor spacing whole multiples of T; `auto` uses it where they are, "
      "`on` refuses a configuration where they are not",
      "`auto`"}},
    {"allow_discontinuous_kernels",
     produce_allow_discontinuous_kernels,
     {"`true` accepts c(0) != 0 or c(1) != 0", "`false`"}},
    {"namespace",
     produce_namespace,
     {"C++ namespace of the header (`a::b`; no keyword, reserved name or component `std`; `pide` only nested)",
      "`pide_gains`"}},
    {"history_sums",
     produce_history_sums,
     {"`auto`, `exponential` or `direct`: the outlet and input history sums (the J(., 0), G(1, .) terms, or k_y "
      "and k_u) as sums of exponentials per smooth segment, evaluated by a block recursion in O(poles) per step at "
      "constant time ([numerics.md](numerics.md) section 9, `pide/exponential_history.hpp`), or as dot products over "
      "the rings. gains_gen fits the controller's own coefficient arrays, splits them at kinks, checks every tap, and "
      "leaves a segment's taps direct when a check fails (listed in the report); `auto` keeps a segment only where "
      "it takes fewer Cortex-M4F instructions than its taps as a dot product (`pide/gains/history_cost.hpp`), "
      "`exponential` wherever its fit passes. `direct` for a core without a fused multiply-add instruction (the "
      "recursion then forms its products in double)",
      "`auto`"}},
    {"history_tolerance",
     produce_history_tolerance,
     {"`auto` and `exponential` only: largest fit error on any tap, relative to the largest coefficient of its ring, 0 "
      "< tol < "
      "0.01",
      "`1e-7` (`float`), `1e-13` (`double`)"}},
    {"output_filter_tau",
     produce_output_filter_tau,
     {"first-order output filter time constant [s], >= 0 (0: none)", "`0`"}},
    {"saturation", produce_saturation, {"`lo, hi` input limits, lo < hi, lo <= 0 <= hi", "none"}},
    {"sensor_range",
     produce_sensor_range,
     {"`lo, hi` plausible samples, lo < hi, lo <= 0 <= hi, each 0 or a normal number of the `scalar`: a sample outside "
      "is a fault like NaN (the channel's last good value is used, the step flags it, a run of bad outlet samples "
      "leads to the safe output); what it cannot catch: "
      "[firmware/README.md](../firmware/README.md#faults-what-the-step-detects-and-what-it-does-not)",
      "none"}},
    {"command_limit",
     produce_command_limit,
     {"B > 0, a normal number of the `scalar`: the step flags a command abs(U_cmd) > B (`kCommandOutOfRange`) and "
      "still applies it; without `command_limit` that flag uses the `saturation` range, with both it uses [-B, B] "
      "while the clamp stays `saturation`'s",
      "none (no flag unless `saturation`)"}},
    {"max_table_bytes", produce_max_table_bytes, {"budget of the header's tables in bytes, 1 ... 2^40", "`262144`"}},
};

constexpr auto kConfigKeyNames = [] {
    std::array<std::string_view, std::size(kConfigKeys)> names{};
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = kConfigKeys[i].name;
    return names;
}();

}  // namespace

std::span<const ConfigKey> config_keys() { return kConfigKeys; }

std::span<const std::string_view> config_key_names() { return kConfigKeyNames; }

}  // namespace pide::gains
