# Refuses a doctest executable with a test case whose name holds ';': ctest cuts the
# name there (it is CMake's list separator), the pieces match no test case, and the
# test would pass having run nothing. Run with cmake -P after each build of a test
# executable (pide_add_test does):  -DTEST_EXECUTABLE=<path>
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND "${TEST_EXECUTABLE}" --list-test-cases --no-colors=true
                OUTPUT_VARIABLE listed RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} --list-test-cases failed (${status}):\n${listed}")
endif()
string(FIND "${listed}" ";" semicolon)
if(NOT semicolon EQUAL -1)
  string(REPLACE ";" "<semicolon>" shown "${listed}")
  string(REGEX MATCHALL "[^\n]*<semicolon>[^\n]*" names "${shown}")
  list(JOIN names "\n  " names)
  message(FATAL_ERROR "${TEST_EXECUTABLE}: a test case name holds ';', which ctest cuts (the test would "
                      "run nothing); rename it:\n  ${names}")
endif()
