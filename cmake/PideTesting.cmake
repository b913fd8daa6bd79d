# Test registration shared by every part (doctest from Debian's doctest-dev).
#   pide_add_test(<name> SOURCES <files...> LIBS <targets...> [PREFIX "<part>: "]
#                 [PROPERTIES <ctest properties of every test case...>])
# builds one doctest executable and registers each TEST_CASE with ctest. A test case
# whose name holds ';' fails the build (PideCheckTestNames.cmake): ctest would cut it.
#
# PIDE_COMPILE_CHECKS (default ON; OFF in the sanitize preset) registers the
# checks made by the compiler alone (ctest label compile) and builds the
# targets only they use: a sanitizer build runs no code of theirs.
option(PIDE_COMPILE_CHECKS "Register the compiler-only checks (label compile) and build their targets" ON)
find_package(doctest REQUIRED)
include(doctest)

# The doctest runner (main and the framework's implementation), compiled once
# and, being third-party code, without sanitizer instrumentation (the test
# executables link the sanitizer runtimes).
add_library(pide_doctest_main STATIC ${PROJECT_SOURCE_DIR}/tests/support/doctest_main.cpp)
target_link_libraries(pide_doctest_main PUBLIC doctest::doctest)
target_compile_definitions(pide_doctest_main PUBLIC DOCTEST_CONFIG_SUPER_FAST_ASSERTS)
target_compile_options(pide_doctest_main PRIVATE -Wall -Wextra ${PIDE_WERROR})

function(pide_add_test name)
  cmake_parse_arguments(ARG "" "PREFIX" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pide_doctest_main ${ARG_LIBS})
  pide_host_options(${name})
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DTEST_EXECUTABLE=$<TARGET_FILE:${name}>
            -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/PideCheckTestNames.cmake
    VERBATIM)
  doctest_discover_tests(${name} TEST_PREFIX "${ARG_PREFIX}" ADD_LABELS 0 PROPERTIES ${ARG_PROPERTIES})
endfunction()
