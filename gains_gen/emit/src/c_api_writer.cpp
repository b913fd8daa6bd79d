#include "pide/gains/c_api_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

#include "pide/gains/digest.hpp"
#include "pide/gains/generate.hpp"
#include "pide/gains/number_format.hpp"
#include "pide/gains_format.hpp"
#include "pide/history_ring.hpp"
#include "pide/project_version.hpp"
#include "pide/status.hpp"

namespace pide::gains {

namespace {

/// Bytes an instance allows for the controller's state beside its three rings
/// (ring heads, the held values, the status and the fault policy: under 100
/// bytes on 32- and 64-bit targets). The source's static_assert checks it.
constexpr std::size_t kInstanceStateAllowanceBytes = 256;

struct Macro {
    std::string name;  ///< after "<PREFIX>_"
    std::string value;
    std::string comment;
    std::string check;  ///< the C++ expression the value must equal (empty: none)
};

std::string upper(std::string_view text) {
    std::string out(text);
    for (char& ch : out) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return out;
}

std::string unsigned_literal(std::size_t value) { return std::to_string(value) + "u"; }

std::string flag_literal(std::uint32_t bit) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%02xu", static_cast<unsigned>(bit));
    return text;
}

}  // namespace

std::string default_c_prefix(const Config& config) {
    std::string prefix;
    for (std::size_t i = 0; i < config.name_space.size(); ++i) {
        if (config.name_space.compare(i, 2, "::") == 0) {
            prefix += '_';
            ++i;
        } else {
            prefix += config.name_space[i];
        }
    }
    return prefix;
}

std::string c_prefix_problem(std::string_view prefix) {
    if (prefix.empty()) return "it is empty";
    if (!std::isalpha(static_cast<unsigned char>(prefix.front()))) return "it must start with a letter";
    for (const char ch : prefix)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_')
            return "it may hold only letters, digits and '_'";
    if (prefix.find("__") != std::string_view::npos) return "'__' makes reserved identifiers";
    if (prefix.back() == '_') return "it must not end in '_' (<prefix>_init would hold '__')";
    return {};
}

namespace {

/// What every part of the two files names: the controller, the prefix, the scalar.
struct CApiContext {
    const Generated& generated;
    const Config& config;
    pide::GainsSettings settings;
    pide::LawShape shape;
    bool outlet;
    std::string p;  ///< the prefix of the functions and types
    std::string P;  ///< the prefix of the macros (upper case)
    std::string scalar, ns, controller_class;
};

CApiContext c_api_context(const Generated& generated, const CApiNames& names) {
    const Config& config = generated.config;
    const pide::GainsSettings settings = gains_settings(generated);
    const bool outlet = settings.feedback == pide::Feedback::outlet;
    return {generated,
            config,
            settings,
            law_shape(generated),
            outlet,
            names.prefix,
            upper(names.prefix),
            config.scalar_is_double ? "double" : "float",
            "::" + config.name_space + "::",
            outlet ? "OutletController" : "Controller"};
}

/// The lags a preload reads (controller.hpp, outlet_controller.hpp): the input ring, and with
/// outlet feedback also the input at lags l + N_o, l + N_o + 1 of each outlet lag l.
std::size_t preload_input_lags(const CApiContext& c) {
    return c.outlet ? std::max(c.shape.input_tap_count(), c.shape.outlet_tap_count() + c.settings.outlet_jump_lag)
                    : c.shape.input_tap_count();
}

/// RAM of one ring's exponential history sums (pide::HistorySumState): the modes' words, the schedule
/// words per segment (pide::kSegmentPhaseWords), and a word of alignment each; 0 for direct sums (within the allowance).
std::size_t history_sum_bytes(const ExponentialFit& fit, std::size_t scalar_bytes) {
    if (fit.segments.empty()) return 0;
    std::size_t words = 0;
    for (const FittedSegment& s : fit.segments) words += firmware_segment(s).state_words();
    return (words + 1) * scalar_bytes + (pide::kSegmentPhaseWords * fit.segments.size() + 1) * sizeof(std::uint32_t);
}

/// The controllers' rings (controller.hpp, outlet_controller.hpp): sensors, outlet, input, and
/// the half jumps of the hold midpoint (one word when there are none), and the state beside them.
std::size_t instance_bytes(const CApiContext& c) {
    const pide::LawShape& shape = c.shape;
    const std::size_t scalar_bytes = c.config.scalar_is_double ? sizeof(double) : sizeof(float);
    const std::size_t ring_words = pide::ring_storage_words(shape.spatial_tap_count()) +
                                   pide::ring_storage_words(shape.outlet_tap_count()) +
                                   pide::ring_storage_words(shape.input_tap_count()) +
                                   (shape.jump_slots > 0 ? pide::ring_storage_words(shape.jump_slots) : 1);
    return ring_words * scalar_bytes + history_sum_bytes(c.generated.history.outlet_fit, scalar_bytes) +
           history_sum_bytes(c.generated.history.input_fit, scalar_bytes) + kInstanceStateAllowanceBytes;
}

/// The C header's macros, each with the C++ expression the source checks it against.
std::vector<Macro> c_api_macros(const CApiContext& c) {
    const Config& config = c.config;
    const pide::GainsSettings& settings = c.settings;
    const pide::LawShape& shape = c.shape;
    const bool outlet = c.outlet;
    const std::string& ns = c.ns;
    const std::string preload_input_check =
        outlet ? "std::max(Controller::kInputTapCount, Controller::kOutletTapCount + Controller::kOutletJumpLag)"
               : "Controller::kInputTapCount";
    std::vector<Macro> macros{
        {"FORMAT_VERSION", unsigned_literal(settings.format_version), "pide::kGainsFormatVersion of the gains",
         ns + "format_version"},
        {"GENERATOR_VERSION", std::string("\"") + pide::kProjectVersion + '"', "gains_gen that wrote this file", ""},
        {"CONFIG_DIGEST", hex_digest(config_digest(config)) + "ull", "FNV-1a 64 of the canonical configuration",
         ns + "config_digest"},
        {"SCALAR_IS_DOUBLE", config.scalar_is_double ? "1" : "0", "1: the samples and the input are double", ""},
        {"FEEDBACK_OUTLET", outlet ? "1" : "0", "1: outlet feedback (one sample per step, the outlet u(1, t_k))", ""},
        {"SENSOR_COUNT", unsigned_literal(settings.sensor_count),
         outlet ? "samples per step: the outlet u(1, t_k) alone"
                : "samples per step, u(y_j), y_j = j/(M-1); the last is the outlet",
         ns + "Gains::sensor_count"},
        {"SPATIAL_TAP_COUNT", unsigned_literal(shape.spatial_tap_count()), "taps of the spatial integral",
         "Controller::kShape.spatial_tap_count()"},
        {"OUTLET_TAP_COUNT", unsigned_literal(shape.outlet_tap_count()), "taps of the outlet (state-delay) history",
         "Controller::kOutletTapCount"},
        {"INPUT_TAP_COUNT", unsigned_literal(shape.input_tap_count()), "taps of the input-delay history",
         "Controller::kInputTapCount"},
        {"TAP_COUNT", unsigned_literal(shape.tap_count()), "all taps: multiply-adds of the law per step",
         "Controller::kTapCount"},
        {"PRELOAD_INPUT_LAGS", unsigned_literal(preload_input_lags(c)),
         "input past a preload reads: U(t_0 - l T), l = 1..this", preload_input_check},
        {"PRELOAD_OUTLET_LAGS", unsigned_literal(shape.outlet_tap_count() - 1),
         "outlet past a preload reads: u(1, t_0 - l T), l = 1..this", "Controller::kOutletTapCount - 1"},
        {"PERIOD_S", double_literal(settings.period_s), "controller sample period T [s]", ns + "period_s"},
        {"INPUT_DELAY_S", double_literal(settings.input_delay_s), "D1 [s]", ns + "input_delay_s"},
        {"STATE_DELAY_S", double_literal(settings.state_delay_s), "D2 [s]", ns + "state_delay_s"},
        {"INSTANCE_BYTES", unsigned_literal(instance_bytes(c)),
         "bytes of one instance: the histories and the controller's state", ""},
        {"STATUS_OK", flag_literal(pide::kStatusOk), "nothing to report", "::pide::kStatusOk"},
    };
    for (const pide::StatusFlagSpec& flag : pide::kStatusFlags)
        macros.push_back({std::string("STATUS_") + flag.c_name, flag_literal(flag.flag), flag.meaning,
                          std::string("::pide::") + flag.name});
    return macros;
}

/// The header's comment (how to use it) and its include guard.
void write_c_header_opening(std::ostream& out, const CApiContext& c) {
    const std::string& p = c.p;
    const std::string& P = c.P;
    const bool outlet = c.outlet;
    out << "/* " << p << ": C interface of pide::" << c.controller_class << "<" << c.config.name_space
        << "::Gains>, generated by gains_gen " << pide::kProjectVersion << ".\n"
        << " * Do not edit. Each " << p << "_instance holds one controller (histories and state, no heap);\n"
        << " * the gains are constants shared by all instances (flash):\n"
        << " *\n"
        << " *     static " << p << "_instance S;\n"
        << " *     " << p << "_init(&S);                   once (or " << p << "_preload for a bumpless start)\n"
        << " *     u = " << p << "_step(&S, samples);      every period T\n"
        << " *\n"
        << (outlet ? " * samples[0] = u(1, t_k), the outlet (" + P + "_SENSOR_COUNT is 1); the step returns\n *"
                   : " * samples[j] = u(y_j, t_k), j < " + P +
                         "_SENSOR_COUNT (the last is the outlet u(1, t_k)); the\n * step returns")
        << " the input to apply until the next step. A bad sample (not finite,\n"
        << " * or outside the configuration's sensor_range) is never stored: the channel's last\n"
        << " * good value is used and the status says so. An instance is used from one context\n"
        << " * at a time (the control interrupt); instances are independent. */\n"
        << "#ifndef " << P << "_H\n#define " << P << "_H\n\n#include <stdint.h>\n\n";
}

/// The instance and the step status.
void write_c_header_types(std::ostream& out, const CApiContext& c) {
    const std::string& p = c.p;
    const std::string& P = c.P;
    out << "/* One controller; its contents are private to " << p << ".cpp. */\n"
        << "typedef struct " << p << "_instance {\n"
        << "    union {\n"
        << "        unsigned char bytes[" << P << "_INSTANCE_BYTES];\n"
        << "        double align_double;\n"
        << "        uint64_t align_u64;\n"
        << "        void *align_pointer;\n"
        << "    } storage;\n"
        << "} " << p << "_instance;\n\n"
        << "/* pide::StepStatus */\n"
        << "typedef struct " << p << "_step_status {\n"
        << "    uint32_t flags;                  /* " << P << "_STATUS_* bits of the last step */\n"
        << "    uint32_t bad_samples;            /* bad samples in the last step */\n"
        << "    uint32_t consecutive_bad_outlet; /* current run of bad outlet samples, saturating */\n"
        << "    uint32_t total_bad_samples;      /* since the last reset, saturating */\n"
        << "    uint32_t total_safe_steps;       /* steps that applied safe_output, since the last reset */\n"
        << "} " << p << "_step_status;\n\n";
}

/// The functions' declarations, each with its comment.
void write_c_header_functions(std::ostream& out, const CApiContext& c) {
    const std::string& p = c.p;
    const std::string& P = c.P;
    const std::string& scalar = c.scalar;
    out << "/* Power-on state: zero history and counters, the default fault policy (5, 0). */\n"
        << "void " << p << "_init(" << p << "_instance *S);\n"
        << "/* One period: samples[" << P << "_SENSOR_COUNT]; returns the input to apply until the next step. */\n"
        << scalar << ' ' << p << "_step(" << p << "_instance *S, const " << scalar << " *samples);\n"
        << "/* Zero history and counters; the fault policy stays. */\n"
        << "void " << p << "_reset(" << p << "_instance *S);\n"
        << "/* Bumpless start after " << p << "_init: reset, then the known past. input_past[l-1] = U(t_0 - l T)\n"
        << " * for l <= input_count, outlet_past[l-1] = u(1, t_0 - l T) (raw samples) for l <= outlet_count;\n"
        << " * the controller reads up to " << P << "_PRELOAD_INPUT_LAGS and " << P
        << "_PRELOAD_OUTLET_LAGS lags, and takes\n"
        << " * the lags past a count (or of a NULL array) as 0; a value that is not finite is stored as 0.\n"
        << " * The fault policy stays. */\n"
        << "void " << p << "_preload(" << p << "_instance *S, const " << scalar
        << " *input_past, uint32_t input_count, const " << scalar << " *outlet_past, uint32_t outlet_count);\n"
        << "/* Flags and counters of the last step. */\n"
        << p << "_step_status " << p << "_status(const " << p << "_instance *S);\n"
        << "/* After max_bad_outlet_steps (>= 1; 0 counts as 1) consecutive bad outlet samples, apply\n"
        << " * safe_output (a non-finite one counts as 0) until the outlet is good again. */\n"
        << "void " << p << "_set_fault_policy(" << p << "_instance *S, uint32_t max_bad_outlet_steps, " << scalar
        << " safe_output);\n\n";
}

std::string c_header_text(const CApiContext& c, const std::vector<Macro>& macros) {
    std::ostringstream out;
    const std::string& P = c.P;
    write_c_header_opening(out, c);
    for (const Macro& m : macros)
        out << "#define " << P << '_' << m.name << ' ' << m.value << "  /* " << m.comment << " */\n";
    out << "\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
    write_c_header_types(out, c);
    write_c_header_functions(out, c);
    out << "#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << P << "_H */\n";
    return std::move(out).str();
}

/// The includes, the controller's type, its checks against the C header, and the instance's controller.
void write_c_source_opening(std::ostream& out, const CApiContext& c, const CApiNames& names,
                            const std::vector<Macro>& macros) {
    const std::string& p = c.p;
    const std::string& P = c.P;
    out << "// " << p << ": the C interface of pide::" << c.controller_class << "<" << c.config.name_space
        << "::Gains>, generated by gains_gen " << pide::kProjectVersion
        << ".\n// Do not edit. Each macro of the C header is checked against the controller.\n"
        << "// Default visibility for the C functions: a shared library built with hidden visibility exports them.\n"
        << "#if defined(__GNUC__)\n#pragma GCC visibility push(default)\n#endif\n"
        << "#include \"" << names.c_header_include << "\"\n"
        << "#if defined(__GNUC__)\n#pragma GCC visibility pop\n#endif\n\n"
        << "#include <algorithm>\n#include <cstddef>\n#include <cstdint>\n#include <new>\n#include <type_traits>\n\n"
        << "#include \"" << names.gains_header_include << "\"\n"
        << "#include \"pide/" << (c.outlet ? "outlet_controller" : "controller") << ".hpp\"\n"
        << "#include \"pide/status.hpp\"\n\n"
        << "namespace {\n\n"
        << "using Controller = ::pide::" << c.controller_class << "<" << c.ns << "Gains>;\n"
        << "using Scalar = Controller::scalar_type;\n\n"
        << "static_assert(std::is_same_v<Scalar, " << c.scalar << ">);\n"
        << "static_assert(std::is_trivially_destructible_v<Controller>);\n"
        << "static_assert(sizeof(Controller) <= sizeof(" << p << "_instance::storage),\n"
        << "              \"" << P
        << "_INSTANCE_BYTES is too small for the controller: regenerate with this gains_gen\");\n"
        << "static_assert(alignof(Controller) <= alignof(" << p << "_instance), \"the instance is under-aligned\");\n";
    for (const Macro& m : macros)
        if (!m.check.empty()) out << "static_assert(" << P << '_' << m.name << " == " << m.check << ");\n";
    out << "static_assert(sizeof(" << p << "_step_status) == 5 * sizeof(std::uint32_t));\n\n"
        << "Controller& controller_of(" << p << "_instance* S) {\n"
        << "    return *std::launder(reinterpret_cast<Controller*>(S->storage.bytes));\n"
        << "}\n"
        << "const Controller& controller_of(const " << p << "_instance* S) {\n"
        << "    return *std::launder(reinterpret_cast<const Controller*>(S->storage.bytes));\n"
        << "}\n\n"
        << "}  // namespace\n\n";
}

/// The functions' definitions.
void write_c_source_functions(std::ostream& out, const CApiContext& c) {
    const std::string& p = c.p;
    const std::string& scalar = c.scalar;
    const std::string step_call = c.outlet ? "controller_of(S).step(samples[0])" : "controller_of(S).step(samples)";
    out << "void " << p << "_init(" << p
        << "_instance* S) { ::new (static_cast<void*>(S->storage.bytes)) Controller(); }\n\n"
        << scalar << ' ' << p << "_step(" << p << "_instance* S, const " << scalar << "* samples) { return "
        << step_call << "; }\n\n"
        << "void " << p << "_reset(" << p << "_instance* S) { controller_of(S).reset(); }\n\n"
        << "void " << p << "_preload(" << p << "_instance* S, const " << scalar
        << "* input_past, std::uint32_t input_count, const " << scalar << "* outlet_past,\n"
        << "    std::uint32_t outlet_count) {\n"
        << "    const std::size_t inputs = input_past ? input_count : 0;\n"
        << "    const std::size_t outlets = outlet_past ? outlet_count : 0;\n"
        << "    Controller& controller = controller_of(S);\n"
        << "    controller.reset();\n"
        << "    controller.preload([&](std::size_t lag) { return lag <= inputs ? input_past[lag - 1] : Scalar(0); },\n"
        << "                       [&](std::size_t lag) { return lag <= outlets ? outlet_past[lag - 1] : Scalar(0); "
           "});\n"
        << "}\n\n"
        << p << "_step_status " << p << "_status(const " << p << "_instance* S) {\n"
        << "    const ::pide::StepStatus& s = controller_of(S).last_status();\n"
        << "    return " << p << "_step_status{s.flags, s.bad_samples, s.consecutive_bad_outlet, s.total_bad_samples,\n"
        << "        s.total_safe_steps};\n"
        << "}\n\n"
        << "void " << p << "_set_fault_policy(" << p << "_instance* S, std::uint32_t max_bad_outlet_steps, " << scalar
        << " safe_output) {\n"
        << "    controller_of(S).set_fault_policy(::pide::FaultPolicy<Scalar>{max_bad_outlet_steps, safe_output});\n"
        << "}\n";
}

std::string c_source_text(const CApiContext& c, const CApiNames& names, const std::vector<Macro>& macros) {
    std::ostringstream out;
    write_c_source_opening(out, c, names, macros);
    write_c_source_functions(out, c);
    return std::move(out).str();
}

}  // namespace

CApiFiles c_api_files(const Generated& generated, const CApiNames& names) {
    const CApiContext context = c_api_context(generated, names);
    const std::vector<Macro> macros = c_api_macros(context);
    return {c_header_text(context, macros), c_source_text(context, names, macros)};
}

}  // namespace pide::gains
