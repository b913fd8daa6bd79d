// pide/gains/c_api_writer.hpp - a C interface, CMSIS style, of the controller
// of one generated gains header (pide::Controller for state feedback,
// pide::OutletController for `feedback = outlet`): a C header (C99 or later,
// also valid C++) and a C++17 source. Each <prefix>_instance holds one
// controller (histories and state, no heap); the coefficient tables are the
// gains header's constants (flash), shared by all instances.
//
//     <prefix>.h                                         (macros upper-case: <PREFIX>_...)
//       <PREFIX>_SENSOR_COUNT                            samples per step (1 with outlet feedback: the outlet)
//       <PREFIX>_SPATIAL_TAP_COUNT, _OUTLET_TAP_COUNT, _INPUT_TAP_COUNT, _TAP_COUNT
//       <PREFIX>_PRELOAD_INPUT_LAGS, _PRELOAD_OUTLET_LAGS   the past a preload reads
//       <PREFIX>_PERIOD_S, _INPUT_DELAY_S, _STATE_DELAY_S   T, D1, D2 [s]
//       <PREFIX>_FORMAT_VERSION, _GENERATOR_VERSION, _CONFIG_DIGEST, _SCALAR_IS_DOUBLE, _FEEDBACK_OUTLET
//       <PREFIX>_INSTANCE_BYTES                          storage of one instance (an upper bound)
//       <PREFIX>_STATUS_*                                every bit of pide::StatusFlag
//       <prefix>_instance, <prefix>_step_status          the controller's storage; pide::StepStatus
//       void   <prefix>_init(<prefix>_instance *S);      power-on state and the default fault policy
//       Scalar <prefix>_step(S, const Scalar *samples);  samples[<PREFIX>_SENSOR_COUNT]; the input to apply
//       void   <prefix>_reset(S);                        zero history and counters, keep the fault policy
//       void   <prefix>_preload(S, input_past, n_input, outlet_past, n_outlet);   bumpless start
//       <prefix>_step_status <prefix>_status(const <prefix>_instance *S);
//       void   <prefix>_set_fault_policy(S, uint32_t max_bad_outlet_steps, Scalar safe_output);
//     <prefix>.cpp
//       includes the C header, the gains header and the controller's header;
//       the definitions, and a static_assert per macro against the controller
//       (the status bits against pide/status.hpp, the instance's size and
//       alignment against the controller's)
//
// Scalar is float or double, the gains header's. Deterministic like the
// gains header: the includes are the relative paths the caller gives.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "pide/gains/generate.hpp"

namespace pide::gains {

struct CApiNames {
    std::string prefix;                ///< C identifier of the functions and the struct (macros: upper case)
    std::string c_header_include;      ///< how the source includes the C header (relative to the source)
    std::string gains_header_include;  ///< how the source includes the gains header (relative to the source)
};

struct CApiFiles {
    std::string header;  ///< the C header
    std::string source;  ///< the C++ source
};

/// The prefix without --c-prefix: the configuration's namespace with "::" as "_".
std::string default_c_prefix(const Config& config);

/// Why prefix cannot name the C interface (empty when it can): it must be a C
/// identifier that starts with a letter, without "__" and not ending in '_'.
std::string c_prefix_problem(std::string_view prefix);

CApiFiles c_api_files(const Generated& generated, const CApiNames& names);

}  // namespace pide::gains
