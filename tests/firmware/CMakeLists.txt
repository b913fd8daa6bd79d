# Firmware tests (host): the controller against an independent long-double
# evaluation of the law, quadrature orders, faults, heap use, and the
# compile-time checks of a gains header.

# Gains headers for pide::Controller, written by gains_gen at build time from
# data/<name>.conf (namespace <name>, header <name>.hpp).
foreach(name IN ITEMS gains_double_frac gains_float_recon gains_double_recon_frac gains_float_trap
                      gains_fine_period gains_no_heap gains_checked gains_singular gains_plausible
                      gains_plausible_outlet)
  pide_generate_gains(firmware_${name} CONFIG data/${name}.conf HEADER_NAME ${name}.hpp)
endforeach()

pide_add_test(firmware_tests
  SOURCES test_law_reference.cpp test_quadrature.cpp
          test_faults.cpp test_no_heap.cpp test_source_correction.cpp
          test_fine_period.cpp test_float_arithmetic.cpp test_history_ring.cpp test_jump_history.cpp test_outlet_controller.cpp
          test_plausible_range.cpp
  LIBS pide::firmware_host pide::gains_pipeline
       pide::firmware_gains_double_frac pide::firmware_gains_float_recon pide::firmware_gains_double_recon_frac
       pide::firmware_gains_float_trap pide::firmware_gains_fine_period pide::firmware_gains_no_heap
       pide::firmware_gains_plausible pide::firmware_gains_plausible_outlet)
pide_firmware_options(firmware_tests)
target_include_directories(firmware_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The block recursion of exponential-sum history coefficients against direct sums.
pide_add_test(firmware_exponential_tests SOURCES test_exponential_history.cpp LIBS pide::firmware)
pide_firmware_options(firmware_exponential_tests)

# The paper's case (i) through the real generator (gains_gen at build time),
# with its C interface (plant.h, the library firmware_test_case_i_c).
pide_generate_gains(firmware_test_case_i CONFIG ${PROJECT_SOURCE_DIR}/configs/paper_case_i.conf
                    HEADER_NAME pide_test_case_i.hpp C_API C_PREFIX plant)
pide_firmware_options(firmware_test_case_i_c)
pide_add_test(firmware_generated_tests
  SOURCES test_generated_gains.cpp test_gains_contract.cpp test_controller_api.cpp test_c_status_flags.cpp
  LIBS pide::firmware_host pide::gains_pipeline pide::firmware_test_case_i pide::firmware_gains_plausible_outlet)
pide_firmware_options(firmware_generated_tests)
target_include_directories(firmware_generated_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# An outlet-feedback plant with its C interface under the same prefix (plant.h).
pide_generate_gains(firmware_test_outlet CONFIG data/c_api_outlet.conf HEADER_NAME c_api_outlet_gains.hpp
                    C_API C_PREFIX plant)
pide_firmware_options(firmware_test_outlet_c)

# Paper case (i) with direct history sums, through the same C interface test.
pide_generate_gains(firmware_test_direct CONFIG data/c_api_direct.conf
                    HEADER_NAME c_api_direct_gains.hpp C_API C_PREFIX plant)
pide_firmware_options(firmware_test_direct_c)

# The C interface from a C11 program, against the C++ controller called directly, for each
# feedback kind: c_api_program.c and c_api_reference.cpp built once per gains.
function(pide_c_api_test name gains header name_space outlet expected_flags)
  add_executable(${name}_program c_api_program.c c_api_reference.cpp)
  target_link_libraries(${name}_program PRIVATE pide::${gains}_c)
  target_compile_definitions(${name}_program PRIVATE PIDE_REFERENCE_GAINS_HEADER="${header}"
    PIDE_REFERENCE_NAMESPACE=${name_space} PIDE_REFERENCE_OUTLET=${outlet} "PIDE_EXPECTED_FLAGS=${expected_flags}")
  set_target_properties(${name}_program PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                                   CXX_STANDARD 17 CXX_EXTENSIONS OFF)
  target_compile_options(${name}_program PRIVATE $<$<COMPILE_LANGUAGE:C>:-pedantic-errors>)
  target_include_directories(${name}_program PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  pide_firmware_options(${name}_program)
  add_test(NAME ${name} COMMAND ${name}_program)
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
endfunction()
pide_c_api_test(firmware_c_api firmware_test_case_i pide_test_case_i.hpp pide_case_i 0
  "PLANT_STATUS_SENSOR_SAMPLE_BAD|PLANT_STATUS_OUTLET_SAMPLE_BAD|PLANT_STATUS_SAFE_OUTPUT")
pide_c_api_test(firmware_c_api_outlet firmware_test_outlet c_api_outlet_gains.hpp c_api_outlet 1
  "PLANT_STATUS_OUTLET_SAMPLE_BAD|PLANT_STATUS_SAFE_OUTPUT|PLANT_STATUS_COMMAND_OUT_OF_RANGE")
pide_c_api_test(firmware_c_api_direct firmware_test_direct c_api_direct_gains.hpp c_api_direct 0
  "PLANT_STATUS_SENSOR_SAMPLE_BAD|PLANT_STATUS_OUTLET_SAMPLE_BAD|PLANT_STATUS_SAFE_OUTPUT")

if(PIDE_COMPILE_CHECKS)
# Compile-time checks: the compiler is run on one file with a broken gains
# header (a generated one with one rule broken); the test passes only when it
# fails with the static_assert's message. A control build of the same file
# without the break must compile: as a test, and as part of the build, which
# also generates the two headers before the tests run.
add_library(compile_fail_gains_control OBJECT compile_fail_gains.cpp)
target_link_libraries(compile_fail_gains_control PRIVATE pide::firmware_gains_checked pide::firmware_gains_singular)
set_target_properties(compile_fail_gains_control PROPERTIES
  CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
pide_firmware_options(compile_fail_gains_control)
get_filename_component(_fw_checked_include ${firmware_gains_checked_HEADER} DIRECTORY)
get_filename_component(_fw_singular_include ${firmware_gains_singular_HEADER} DIRECTORY)
set(_fw_syntax_check ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
    -I${PROJECT_SOURCE_DIR}/firmware/include -I${_fw_checked_include} -I${_fw_singular_include}
    ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail_gains.cpp)
add_test(NAME firmware_compile_fail_format_version COMMAND ${_fw_syntax_check} -DPIDE_BREAK_VERSION)
set_tests_properties(firmware_compile_fail_format_version PROPERTIES
  PASS_REGULAR_EXPRESSION "GainsRule::format_version_mismatch")
add_test(NAME firmware_compile_fail_table_size COMMAND ${_fw_syntax_check} -DPIDE_BREAK_SIZE)
set_tests_properties(firmware_compile_fail_table_size PROPERTIES
  PASS_REGULAR_EXPRESSION "GainsRule::table_length_mismatch; pide::GainsTable table = pide::GainsTable::j1")
add_test(NAME firmware_compile_fail_implicit COMMAND ${_fw_syntax_check} -DPIDE_BREAK_IMPLICIT)
set_tests_properties(firmware_compile_fail_implicit PROPERTIES
  PASS_REGULAR_EXPRESSION "GainsRule::implicit_factor_zero")
add_test(NAME firmware_compile_fail_tap_budget COMMAND ${_fw_syntax_check} -DPIDE_BREAK_BUDGET)
set_tests_properties(firmware_compile_fail_tap_budget PROPERTIES
  PASS_REGULAR_EXPRESSION "more than pide::kMaxCompileTimeSpatialNodes spatial intervals")
add_test(NAME firmware_compile_fail_input_delay COMMAND ${_fw_syntax_check} -DPIDE_BREAK_INPUT_DELAY)
set_tests_properties(firmware_compile_fail_input_delay PROPERTIES
  PASS_REGULAR_EXPRESSION "GainsRule::input_delay_has_no_lag")
add_test(NAME firmware_compile_fail_control COMMAND ${_fw_syntax_check} -Wall -Wextra -Werror)

# The feedback kind and the format: each controller refuses the other kind's
# header, and a header of the previous format reports its version.
set(_fw_kind_check ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/firmware/include
    ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail_kind.cpp)
add_test(NAME firmware_compile_fail_outlet_header_in_controller COMMAND ${_fw_kind_check} -DPIDE_BREAK_OUTLET_IN_STATE)
set_tests_properties(firmware_compile_fail_outlet_header_in_controller PROPERTIES
  PASS_REGULAR_EXPRESSION "the gains header is for outlet feedback \\(feedback = outlet\\): use pide::OutletController")
add_test(NAME firmware_compile_fail_state_header_in_outlet_controller COMMAND ${_fw_kind_check} -DPIDE_BREAK_STATE_IN_OUTLET)
set_tests_properties(firmware_compile_fail_state_header_in_outlet_controller PROPERTIES
  PASS_REGULAR_EXPRESSION "the gains header is for state feedback \\(feedback = state\\): use pide::Controller")
add_test(NAME firmware_compile_fail_stale_format COMMAND ${_fw_kind_check} -DPIDE_BREAK_STALE_FORMAT)
set_tests_properties(firmware_compile_fail_stale_format PROPERTIES
  PASS_REGULAR_EXPRESSION "GainsRule::format_version_mismatch")
add_test(NAME firmware_compile_fail_kind_control COMMAND ${_fw_kind_check} -Wall -Wextra -Werror)

# Every firmware header compiles on its own, in C++17 as the MCU build does
# (no exceptions, no RTTI), with the firmware warnings and every libm name
# poisoned (poison_libm.hpp); no_libm_step.cpp compiles both controllers' step
# on generated headers under the same poison ...
file(GLOB _fw_public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/firmware/include/pide/*.hpp)
set(_fw_header_sources "")
foreach(_header IN LISTS _fw_public_headers)
  get_filename_component(_name ${_header} NAME_WE)
  set(_source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${_name}.cpp)
  file(CONFIGURE OUTPUT ${_source} CONTENT "#include \"poison_libm.hpp\"\n#include \"pide/${_name}.hpp\"\n")
  list(APPEND _fw_header_sources ${_source})
endforeach()
add_library(firmware_header_check OBJECT ${_fw_header_sources} no_libm_step.cpp)
target_link_libraries(firmware_header_check PRIVATE pide::firmware pide::firmware_gains_no_heap
                                                    pide::firmware_gains_plausible_outlet)
target_include_directories(firmware_header_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(firmware_header_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(firmware_header_check PRIVATE -fno-exceptions -fno-rtti)
pide_firmware_options(firmware_header_check)

# ... and none of them reaches a host-only standard header, directly or through another.
add_test(NAME firmware_headers_mcu_only
  COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/firmware/include
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_mcu_headers.cmake)

# Checks made by the compiler alone: the sanitizer preset skips them (label compile).
set_property(TEST firmware_compile_fail_format_version firmware_compile_fail_table_size firmware_compile_fail_implicit
             firmware_compile_fail_tap_budget firmware_compile_fail_input_delay firmware_compile_fail_control
             firmware_compile_fail_outlet_header_in_controller firmware_compile_fail_state_header_in_outlet_controller
             firmware_compile_fail_stale_format firmware_compile_fail_kind_control firmware_headers_mcu_only
             APPEND PROPERTY LABELS compile)
endif()  # PIDE_COMPILE_CHECKS

# The C interface as a shared library (C_API SHARED), stepped from Python with ctypes
# (examples/ctypes/step_controller.py) against the C++ controller; skipped without python3.
pide_generate_gains(ctypes_plant CONFIG data/ctypes_plant.conf HEADER_NAME ctypes_plant_gains.hpp
                    C_API C_PREFIX plant SHARED)
add_executable(ctypes_reference ctypes_reference.cpp)
target_link_libraries(ctypes_reference PRIVATE pide::ctypes_plant)
pide_firmware_options(ctypes_reference)
find_program(PIDE_PYTHON3 python3)
add_test(NAME firmware_c_api_ctypes
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${PIDE_PYTHON3} -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/ctypes/step_controller.py
          -DLIBRARY=$<TARGET_FILE:ctypes_plant_c> -DHEADER=${ctypes_plant_C_HEADER}
          -DREFERENCE=$<TARGET_FILE:ctypes_reference> -P ${CMAKE_CURRENT_SOURCE_DIR}/run_ctypes.cmake)
set_tests_properties(firmware_c_api_ctypes PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")

# Outlet-feedback headers of the paper's cases at T = 0.01 (outlet_case_i, outlet_case_ii)
# and T = 0.001 (..._t001), from data/<name>.conf (namespace <name>, header <name>.hpp);
# host_sim's outlet_header_loop_test runs the first two in the loop.
foreach(name IN ITEMS outlet_case_i outlet_case_ii outlet_case_i_t001 outlet_case_ii_t001)
  pide_generate_gains(firmware_${name} CONFIG data/${name}.conf HEADER_NAME ${name}.hpp)
endforeach()

# Taps per step of those headers against (2 + D2)/T + (2 + D1)/T.
pide_add_test(firmware_outlet_taps_tests SOURCES test_outlet_taps.cpp
              LIBS pide::firmware pide::firmware_outlet_case_i pide::firmware_outlet_case_ii
                   pide::firmware_outlet_case_i_t001 pide::firmware_outlet_case_ii_t001)

# A generated outlet header compiles against pide::OutletController (firmware warnings,
# C++17) and pide::Controller refuses it.
add_library(firmware_outlet_header_kind_check OBJECT outlet_header_kind.cpp)
target_link_libraries(firmware_outlet_header_kind_check PRIVATE pide::firmware_outlet_case_i)
set_target_properties(firmware_outlet_header_kind_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                                                                   CXX_EXTENSIONS OFF)
pide_firmware_options(firmware_outlet_header_kind_check)
get_filename_component(_fw_outlet_case_i_include "${firmware_outlet_case_i_HEADER}" DIRECTORY)
set(_fw_outlet_kind_check ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/firmware/include
    -I${_fw_outlet_case_i_include} ${CMAKE_CURRENT_SOURCE_DIR}/outlet_header_kind.cpp)
add_test(NAME firmware_generated_outlet_header_in_state_controller COMMAND ${_fw_outlet_kind_check}
                                                                          -DPIDE_STATE_CONTROLLER)
set_tests_properties(firmware_generated_outlet_header_in_state_controller PROPERTIES
  PASS_REGULAR_EXPRESSION "the gains header is for outlet feedback \\(feedback = outlet\\): use pide::OutletController")
add_test(NAME firmware_generated_outlet_header_in_outlet_controller COMMAND ${_fw_outlet_kind_check}
                                                                           -Wall -Wextra -Werror)
set_property(TEST firmware_generated_outlet_header_in_state_controller
                  firmware_generated_outlet_header_in_outlet_controller APPEND PROPERTY LABELS compile)

# pide::layout::whole_periods against closed-form cases.
pide_add_test(firmware_layout_tests SOURCES test_layout.cpp LIBS pide::firmware)
pide_firmware_options(firmware_layout_tests)
