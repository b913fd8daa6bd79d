# Helpers shared by the suites: the doctest runner (doctest_main.cpp, built as
# pide_doctest_main by cmake/PideTesting.cmake), the SVG/HTML well-formedness
# check (xml_check.hpp) and the exit-code check of an executable
# (expect_exit.cmake, path in PIDE_TEST_EXPECT_EXIT).
add_library(pide_test_xml_check STATIC xml_check.cpp)
target_include_directories(pide_test_xml_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(pide_test_xml_check PUBLIC cxx_std_17)
pide_host_options(pide_test_xml_check)

set(PIDE_TEST_EXPECT_EXIT ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake PARENT_SCOPE)
