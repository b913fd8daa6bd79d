# Output feedback (feedback = outlet) through gains_gen: configuration keys and periods,
# the generation (filters, CSV, report, budget), the command line, a generated header
# against the firmware controllers, and the closed loop through host_sim's plant.
set(outlet_configs "${CMAKE_CURRENT_SOURCE_DIR}/configs")

pide_add_test(outlet_gen_test SOURCES config_test.cpp generate_test.cpp LIBS pide::gains_emit)
target_compile_definitions(outlet_gen_test PRIVATE PIDE_OUTLET_CASE_I_CONFIG="${outlet_configs}/case_i_t010.conf")

# Headers generated at build time for the paper's cases at T = 0.01 and 0.001.
pide_generate_gains(outlet_case_i CONFIG configs/case_i_t010.conf)
pide_generate_gains(outlet_case_ii CONFIG configs/case_ii_t010.conf)
pide_generate_gains(outlet_case_i_t001 CONFIG configs/case_i_t001.conf)
pide_generate_gains(outlet_case_ii_t001 CONFIG configs/case_ii_t001.conf)

# Taps per step of those headers against (2 + D2)/T + (2 + D1)/T.
pide_add_test(outlet_taps_test SOURCES taps_bound_test.cpp
              LIBS pide::firmware outlet_case_i outlet_case_ii outlet_case_i_t001 outlet_case_ii_t001)

# The outlet header compiles against pide::OutletController (firmware warnings, C++17) and
# pide::Controller refuses it.
add_library(outlet_header_check OBJECT header_in_state_controller.cpp)
target_link_libraries(outlet_header_check PRIVATE outlet_case_i)
set_target_properties(outlet_header_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
pide_firmware_options(outlet_header_check)
if(PIDE_COMPILE_CHECKS)
get_filename_component(outlet_case_i_include "${outlet_case_i_HEADER}" DIRECTORY)
set(_outlet_kind_check ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/firmware/include
    -I${outlet_case_i_include} ${CMAKE_CURRENT_SOURCE_DIR}/header_in_state_controller.cpp)
add_test(NAME outlet_header_in_state_controller COMMAND ${_outlet_kind_check} -DPIDE_STATE_CONTROLLER)
set_tests_properties(outlet_header_in_state_controller PROPERTIES
  PASS_REGULAR_EXPRESSION "the gains header is for outlet feedback \\(feedback = outlet\\): use pide::OutletController")
add_test(NAME outlet_header_in_outlet_controller COMMAND ${_outlet_kind_check} -Wall -Wextra -Werror)
set_property(TEST outlet_header_in_state_controller outlet_header_in_outlet_controller APPEND PROPERTY LABELS compile)
endif()

if(PIDE_BUILD_HOST_SIM)
  pide_add_test(outlet_closed_loop_test SOURCES closed_loop_test.cpp $<TARGET_OBJECTS:outlet_header_check>
                LIBS pide::sim pide::firmware_host outlet_case_i outlet_case_ii)
  target_compile_definitions(outlet_closed_loop_test PRIVATE
    PIDE_OUTLET_CASE_I_CONFIG="${outlet_configs}/case_i_t010.conf"
    PIDE_OUTLET_CASE_I_T001_CONFIG="${outlet_configs}/case_i_t001.conf"
    PIDE_OUTLET_CASE_II_T001_CONFIG="${outlet_configs}/case_ii_t001.conf")
endif()

# The command line: a successful run (summary, files, rows) and refused configurations.
add_test(NAME outlet_gains_gen_cli.ok
  COMMAND ${CMAKE_COMMAND} -DGAINS_GEN=$<TARGET_FILE:gains_gen> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/ok
          -DCONFIG=${outlet_configs}/small.conf -DTAPS_Y=27 -DTAPS_U=52 -DPERIOD=0.05
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_outlet_cli.cmake)
function(outlet_cli_error name error_regex config)
  set(extra_args "")
  foreach(arg IN LISTS ARGN)
    string(APPEND extra_args "|${arg}")
  endforeach()
  add_test(NAME outlet_gains_gen_cli.${name}
    COMMAND ${CMAKE_COMMAND} -DGAINS_GEN=$<TARGET_FILE:gains_gen>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${name} -DEXPECT_EXIT=2 -DEXPECT_ERROR=${error_regex}
            "-DARGS=--config|${outlet_configs}/${config}|--out|@W@/gains.hpp|--report|@W@/report.json|--csv|@W@/csv${extra_args}"
            -DCHECK_CLEAN=ON -P ${PROJECT_SOURCE_DIR}/tests/gains_gen/run_gains_gen.cmake)
endfunction()
outlet_cli_error(sensors "with_sensors.conf:7: key 'sensors': value '11': feedback = outlet \\(line 6\\) measures the outlet"
  with_sensors.conf)
outlet_cli_error(period
  "off_grid_period.conf:5: key 'period': value '0.003': .* not whole numbers.*the nearest usable periods are 0.003003003003003003 \\(1/333\\) and 0.0029940119760479044 \\(1/334\\)"
  off_grid_period.conf)
outlet_cli_error(budget
  "small_budget.conf:6: key 'period': value '0.05': the outlet filters would take at least 316 bytes \\(k_y 27 and k_u 52 taps of float"
  small_budget.conf)
