// The C interface text (pide/gains/c_api_writer.hpp): prefixes, the macros
// and declarations per scalar and per feedback kind, the includes as given,
// and a status macro for every flag of firmware/include/pide/status.hpp (read
// from the file itself). Compiling and running it: tests/firmware/c_api_*.c,
// test_generated_header.cpp.
#include "pide/gains/c_api_writer.hpp"

#include <doctest/doctest.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "pide/project_version.hpp"
#include "pide/status.hpp"

namespace {

const std::string kPlant =
    "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 0.5\nD2 = 0.73\nperiod = 0.05\nsensors = 11\n"
    "grid = 20\n";

const std::string kOutletPlant =
    "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 0.5\nD2 = 0.3\nperiod = 0.05\ngrid = 40\n"
    "feedback = outlet\nfilter_tolerance = 0.01\n";

pide::gains::CApiFiles files_of(const std::string& config, const std::string& extra) {
    const pide::gains::Generated generated = pide::gains::generate(pide::gains::parse_config(config + extra, "p.conf"));
    return pide::gains::c_api_files(generated, {"board_plant", "../include/plant.h", "../include/plant.hpp"});
}

pide::gains::CApiFiles files(const std::string& extra) { return files_of(kPlant, extra); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("C interface: the default prefix is the namespace, and a prefix must be a plain C identifier") {
    pide::gains::Config config = pide::gains::parse_config(kPlant + "namespace = board::plant_a\n", "p.conf");
    CHECK(pide::gains::default_c_prefix(config) == "board_plant_a");
    CHECK(pide::gains::c_prefix_problem("plant2").empty());
    CHECK(pide::gains::c_prefix_problem("a_b").empty());
    for (const char* bad : {"", "_plant", "2plant", "pl-ant", "pl__ant", "plant_", "pl ant"}) {
        CAPTURE(bad);
        CHECK_FALSE(pide::gains::c_prefix_problem(bad).empty());
    }
}

TEST_CASE("C interface: float header, macros, declarations and includes") {
    const pide::gains::CApiFiles c = files("");
    for (const std::string& line : {
             std::string("#ifndef BOARD_PLANT_H"),
             std::string("#include <stdint.h>"),
             "#define BOARD_PLANT_FORMAT_VERSION " + std::to_string(pide::kGainsFormatVersion) + "u",
             "#define BOARD_PLANT_GENERATOR_VERSION \"" + std::string(pide::kProjectVersion) + "\"",
             std::string("#define BOARD_PLANT_SCALAR_IS_DOUBLE 0"),
             std::string("#define BOARD_PLANT_SENSOR_COUNT 11u"),
             std::string("#define BOARD_PLANT_PERIOD_S 0.05"),
             std::string("#define BOARD_PLANT_STATUS_SAFE_OUTPUT 0x04u"),
             std::string("#define BOARD_PLANT_STATUS_COMMAND_OUT_OF_RANGE 0x20u"),
             std::string("#define BOARD_PLANT_FEEDBACK_OUTLET 0"),
             std::string("} board_plant_step_status;"),
             std::string("} board_plant_instance;"),
             std::string("unsigned char bytes[BOARD_PLANT_INSTANCE_BYTES];"),
             std::string("void board_plant_init(board_plant_instance *S);"),
             std::string("float board_plant_step(board_plant_instance *S, const float *samples);"),
             std::string("void board_plant_reset(board_plant_instance *S);"),
             std::string("void board_plant_preload(board_plant_instance *S, const float *input_past, uint32_t "
                         "input_count, const float *outlet_past, uint32_t outlet_count);"),
             std::string("board_plant_step_status board_plant_status(const board_plant_instance *S);"),
             std::string("void board_plant_set_fault_policy(board_plant_instance *S, uint32_t max_bad_outlet_steps, "
                         "float safe_output);"),
             std::string("not finite,\n * or outside the configuration's sensor_range"),
             std::string("extern \"C\" {"),
         }) {
        CAPTURE(line);
        CHECK(contains(c.header, line));
    }
    CHECK_FALSE(contains(c.header, "#include \"pide/"));  // plain C: no C++ header
    for (const std::string& line : {
             std::string("#include \"../include/plant.h\""),
             std::string("#include \"../include/plant.hpp\""),
             std::string("#include \"pide/controller.hpp\""),
             std::string("using Controller = ::pide::Controller<::pide_gains::Gains>;"),
             std::string("static_assert(BOARD_PLANT_TAP_COUNT == Controller::kTapCount);"),
             std::string("static_assert(BOARD_PLANT_STATUS_COMMAND_OUT_OF_RANGE == ::pide::kCommandOutOfRange);"),
             std::string("static_assert(sizeof(Controller) <= sizeof(board_plant_instance::storage),"),
             std::string("return controller_of(S).step(samples); }"),
         }) {
        CAPTURE(line);
        CHECK(contains(c.source, line));
    }
    CHECK_FALSE(contains(c.header + c.source, "p.conf"));  // no paths but the includes given
    CHECK(files("").header == c.header);                   // reproducible
}

TEST_CASE("C interface: a double header takes and returns double") {
    const pide::gains::CApiFiles c = files("scalar = double\n");
    CHECK(contains(c.header, "#define BOARD_PLANT_SCALAR_IS_DOUBLE 1"));
    CHECK(contains(c.header, "double board_plant_step(board_plant_instance *S, const double *samples);"));
    CHECK(contains(c.header, "uint32_t max_bad_outlet_steps, double safe_output);"));
    CHECK(contains(c.header, "const double *input_past"));
    CHECK(contains(c.source, "static_assert(std::is_same_v<Scalar, double>);"));
}

TEST_CASE("C interface: outlet feedback wraps pide::OutletController through the same functions") {
    const pide::gains::CApiFiles c = files_of(kOutletPlant, "");
    for (const std::string& line : {
             std::string("#define BOARD_PLANT_FEEDBACK_OUTLET 1"),
             std::string("#define BOARD_PLANT_SENSOR_COUNT 1u"),
             std::string("#define BOARD_PLANT_SPATIAL_TAP_COUNT 0u"),
             // 1 + D2 over T = 0.05 is 26 lags; with the lag 0, 27 taps (small.conf's filter cut).
             std::string("#define BOARD_PLANT_OUTLET_TAP_COUNT 27u"),
             std::string("#define BOARD_PLANT_PRELOAD_OUTLET_LAGS 26u"),
             // the outlet lags up to 26, each with the input at lags l + N_o and l + N_o + 1, N_o = (1 + D1)/T = 30
             std::string("#define BOARD_PLANT_PRELOAD_INPUT_LAGS 57u"),
             std::string("float board_plant_step(board_plant_instance *S, const float *samples);"),
         }) {
        CAPTURE(line);
        CHECK(contains(c.header, line));
    }
    CHECK(contains(c.source, "#include \"pide/outlet_controller.hpp\""));
    CHECK(contains(c.source, "using Controller = ::pide::OutletController<::pide_gains::Gains>;"));
    CHECK(contains(c.source, "return controller_of(S).step(samples[0]); }"));
}

namespace {

/// kCommandOutOfRange -> COMMAND_OUT_OF_RANGE
std::string macro_name(const std::string& constant) {
    std::string out;
    for (std::size_t i = 1; i < constant.size(); ++i) {
        const char ch = constant[i];
        if (std::isupper(static_cast<unsigned char>(ch)) && i > 1) out += '_';
        out += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    }
    return out;
}

}  // namespace

TEST_CASE("C interface: a status macro for every flag that firmware/include/pide/status.hpp declares") {
    std::ifstream in(PIDE_STATUS_HEADER);
    REQUIRE(in);
    std::stringstream text;
    text << in.rdbuf();
    const std::string status_hpp = text.str();
    const pide::gains::CApiFiles c = files("");
    std::size_t declared = 0;
    std::istringstream lines(status_hpp);
    for (std::string line; std::getline(lines, line);) {
        // "inline constexpr std::uint32_t kName = 1u << N;  ///< ..." (no std::regex: GCC 12 warns inside it
        // under the sanitizers)
        const std::string declaration = "inline constexpr std::uint32_t k";
        const auto shift = line.find(" = 1u << ");
        if (line.rfind(declaration, 0) != 0 || shift == std::string::npos) continue;
        ++declared;
        const std::size_t name_at = declaration.size() - 1;
        const std::string constant = line.substr(name_at, shift - name_at);
        const unsigned bit = 1u << std::stoul(line.substr(shift + 9));
        char value[16];
        std::snprintf(value, sizeof value, "0x%02xu", bit);
        const std::string define = "#define BOARD_PLANT_STATUS_" + macro_name(constant) + " " + value + "  /*";
        CAPTURE(define);
        CHECK(contains(c.header, define));
        CHECK(contains(c.source, "== ::pide::" + constant + ");"));
    }
    CHECK(declared >= 6);
    CHECK(declared == pide::kStatusFlagCount);
    std::size_t macros = 0;
    for (std::size_t at = c.header.find("#define BOARD_PLANT_STATUS_"); at != std::string::npos;
         at = c.header.find("#define BOARD_PLANT_STATUS_", at + 1))
        ++macros;
    CHECK(macros == declared + 1);  // and STATUS_OK
}
