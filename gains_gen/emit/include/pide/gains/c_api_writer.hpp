// pide/gains/c_api_writer.hpp - a C interface of pide::Controller for one
// generated gains header: a C header (C99 or later, also valid C++) and a
// C++17 source that holds one static pide::Controller<ns::Gains> (no heap).
//
//     <prefix>.h                                         (macros upper-case: <PREFIX>_...)
//       <PREFIX>_SENSOR_COUNT, _SPATIAL_TAP_COUNT, _OUTLET_TAP_COUNT,
//       _INPUT_TAP_COUNT, _TAP_COUNT                     unsigned integer constants
//       <PREFIX>_PERIOD_S, _INPUT_DELAY_S, _STATE_DELAY_S   T, D1, D2 [s]
//       <PREFIX>_FORMAT_VERSION, _GENERATOR_VERSION, _CONFIG_DIGEST, _SCALAR_IS_DOUBLE
//       <PREFIX>_STATUS_*                                the bits of pide::StatusFlag
//       <prefix>_step_status                             pide::StepStatus as a plain struct
//       void   <prefix>_init(void);                      reset() and the default fault policy
//       Scalar <prefix>_step(const Scalar *samples);     samples[<PREFIX>_SENSOR_COUNT]; the input to apply
//       void   <prefix>_reset(void);                     zero history and counters, keep the fault policy
//       <prefix>_step_status <prefix>_status(void);      flags and counters of the last step
//       void   <prefix>_set_fault_policy(uint32_t max_bad_outlet_steps, Scalar safe_output);
//     <prefix>.cpp
//       includes the C header, the gains header and pide/controller.hpp; the
//       definitions, and a static_assert per macro against the controller's constant
//
// Scalar is float or double, the gains header's. Deterministic like the
// gains header: the includes are the relative paths the caller gives.
#pragma once

#include <string>
#include <string_view>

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
