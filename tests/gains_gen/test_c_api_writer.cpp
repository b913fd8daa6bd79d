// The C interface text (pide/gains/c_api_writer.hpp): prefixes, the macros
// and declarations per scalar, and the includes as given. Compiling and
// running it: tests/firmware/c_api_program.c, generated_header_test.cpp.
#include "pide/gains/c_api_writer.hpp"

#include <doctest/doctest.h>

#include <string>

#include "pide/project_version.hpp"

namespace {

const std::string kPlant = "c = sin(pi * x)\nf = exp(x + y^2)\nD1 = 0.5\nD2 = 0.73\nperiod = 0.05\nsensors = 11\n"
                           "grid = 20\n";

pide::gains::CApiFiles files(const std::string& extra) {
    const pide::gains::Generated generated =
        pide::gains::generate(pide::gains::parse_config(kPlant + extra, "p.conf"));
    return pide::gains::c_api_files(generated, {"board_plant", "../include/plant.h", "../include/plant.hpp"});
}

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
             std::string("} board_plant_step_status;"),
             std::string("void board_plant_init(void);"),
             std::string("float board_plant_step(const float *samples);"),
             std::string("void board_plant_reset(void);"),
             std::string("board_plant_step_status board_plant_status(void);"),
             std::string("void board_plant_set_fault_policy(uint32_t max_bad_outlet_steps, float safe_output);"),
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
             std::string("float board_plant_step(const float *samples) { return controller.step(samples); }"),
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
    CHECK(contains(c.header, "double board_plant_step(const double *samples);"));
    CHECK(contains(c.header, "void board_plant_set_fault_policy(uint32_t max_bad_outlet_steps, double safe_output);"));
    CHECK(contains(c.source, "static_assert(std::is_same_v<Controller::scalar_type, double>);"));
}
