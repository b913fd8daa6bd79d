# Firmware tests (host): the controller against an independent long-double
# evaluation of the law, quadrature orders, faults, heap use, and the
# compile-time checks of a gains header.
pide_add_test(firmware_tests
  SOURCES test_main.cpp test_law_reference.cpp test_quadrature.cpp
          test_faults.cpp test_no_heap.cpp
  LIBS pide::firmware)
pide_firmware_options(firmware_tests)
target_include_directories(firmware_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Compile-time checks: the compiler is run on one file with a broken gains
# header; the test passes only when it fails with the static_assert's message.
# A control build of the same file without the break must compile.
set(_fw_syntax_check ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
    -I${PROJECT_SOURCE_DIR}/firmware/include -I${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail_gains.cpp)
add_test(NAME firmware_compile_fail_format_version COMMAND ${_fw_syntax_check} -DPIDE_BREAK_VERSION)
set_tests_properties(firmware_compile_fail_format_version PROPERTIES
  PASS_REGULAR_EXPRESSION "format_version does not match pide::kGainsFormatVersion")
add_test(NAME firmware_compile_fail_table_size COMMAND ${_fw_syntax_check} -DPIDE_BREAK_SIZE)
set_tests_properties(firmware_compile_fail_table_size PROPERTIES
  PASS_REGULAR_EXPRESSION "table j1 must have spatial_node_count entries")
add_test(NAME firmware_compile_fail_control COMMAND ${_fw_syntax_check} -Wall -Wextra -Werror)
