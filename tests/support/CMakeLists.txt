# Helpers shared by the suites: the doctest runner (doctest_main.cpp, built as
# pide_doctest_main by cmake/PideTesting.cmake), the SVG/HTML well-formedness
# check (xml_check.hpp) and the exit-code check of an executable
# (expect_exit.cmake, path in PIDE_TEST_EXPECT_EXIT).
add_library(pide_test_xml_check STATIC xml_check.cpp)
target_include_directories(pide_test_xml_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(pide_test_xml_check PUBLIC cxx_std_17)
pide_host_options(pide_test_xml_check)

set(PIDE_TEST_EXPECT_EXIT ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake PARENT_SCOPE)

# The registration refuses a test case name with ';' (ctest would cut it and the test
# would run nothing): checked on an executable that has one.
add_executable(pide_test_semicolon_name semicolon_test_name.cpp)
target_link_libraries(pide_test_semicolon_name PRIVATE pide_doctest_main)
pide_host_options(pide_test_semicolon_name)
add_test(NAME "test registration: a test case name holding a semicolon is refused"
         COMMAND ${CMAKE_COMMAND} -DEXPECTED_CODE=1
                 "-DEXPECTED_OUTPUT=which ctest cuts.*a name cut by ctest<semicolon> the second half"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake --
                 ${CMAKE_COMMAND} -DTEST_EXECUTABLE=$<TARGET_FILE:pide_test_semicolon_name>
                 -P ${PROJECT_SOURCE_DIR}/cmake/PideCheckTestNames.cmake)
