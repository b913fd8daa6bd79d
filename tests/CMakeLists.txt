find_package(doctest REQUIRED)
include(doctest)

# pide_add_test(<name> SOURCES <files...> LIBS <targets...>)
# One doctest executable, each TEST_CASE registered with ctest.
function(pide_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE doctest::doctest ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE DOCTEST_CONFIG_SUPER_FAST_ASSERTS)
  pide_host_options(${name})
  doctest_discover_tests(${name} ADD_LABELS 0)
endfunction()

add_subdirectory(solver)
add_subdirectory(gains_gen)
add_subdirectory(firmware)
add_subdirectory(host_sim)
