# Test registration shared by every part (doctest from Debian's doctest-dev).
#   pide_add_test(<name> SOURCES <files...> LIBS <targets...> [PREFIX "<part>: "])
# builds one doctest executable and registers each TEST_CASE with ctest.
find_package(doctest REQUIRED)
include(doctest)

function(pide_add_test name)
  cmake_parse_arguments(ARG "" "PREFIX" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE doctest::doctest ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE DOCTEST_CONFIG_SUPER_FAST_ASSERTS)
  pide_host_options(${name})
  doctest_discover_tests(${name} TEST_PREFIX "${ARG_PREFIX}" ADD_LABELS 0)
endfunction()
