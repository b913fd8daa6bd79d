# Tests of the host_sim command line: the library in-process (test_host_sim_cli)
# and the executable's exit codes and messages (expect_exit.cmake).
# host_sim/ is added before the top level calls enable_testing(), so when
# testing is not yet on, enable it for this directory and link this
# directory's test file into the top-level one.
if(NOT CMAKE_TESTING_ENABLED)
  enable_testing()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/ctest_link.cmake "subdirs(\"${CMAKE_CURRENT_BINARY_DIR}\")\n")
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY TEST_INCLUDE_FILES
               ${CMAKE_CURRENT_BINARY_DIR}/ctest_link.cmake)
endif()
find_package(doctest REQUIRED)
include(doctest)

add_executable(test_host_sim_cli
  test_main.cpp
  synthetic_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../../plot/tests/xml_check.cpp
  test_options.cpp
  test_outputs.cpp
  test_app.cpp)
target_include_directories(test_host_sim_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../plot/tests)
target_link_libraries(test_host_sim_cli PRIVATE doctest::doctest pide::host_sim_cli)
target_compile_definitions(test_host_sim_cli PRIVATE DOCTEST_CONFIG_SUPER_FAST_ASSERTS
  PIDE_CLI_TEST_CONFIGS="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_CLI_TEST_PAPER_CONFIGS="${CMAKE_CURRENT_SOURCE_DIR}/paper_configs")
pide_host_options(test_host_sim_cli)
doctest_discover_tests(test_host_sim_cli TEST_PREFIX "host_sim cli: " ADD_LABELS 0)

# The executable itself: exit code and a regular expression on its output.
function(host_sim_expect name code regex)
  add_test(NAME "host_sim exe: ${name}"
           COMMAND ${CMAKE_COMMAND} -DEXPECTED_CODE=${code} "-DEXPECTED_OUTPUT=${regex}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake -- $<TARGET_FILE:host_sim> ${ARGN})
endfunction()
set(cfg ${CMAKE_CURRENT_SOURCE_DIR}/configs)
set(out ${CMAKE_CURRENT_BINARY_DIR}/exe_out)
host_sim_expect("help" 0 "usage:" --help)
host_sim_expect("no arguments" 2 "no options given" )
host_sim_expect("unknown option" 2 "unknown option '--frobnicate'" --frobnicate)
host_sim_expect("bad number" 2 "option --t-end: value '1e': not a number"
                --config ${cfg}/quick_case_i.conf --scenario open --t-end 1e --out ${out})
host_sim_expect("bad scenario" 2 "option --scenario: value 'closed'"
                --config ${cfg}/quick_case_i.conf --scenario closed --out ${out})
host_sim_expect("config error" 2 "bad_number.conf:3.*D1.*1x"
                --config ${cfg}/bad_number.conf --scenario open --out ${out})
host_sim_expect("plant grid the simulator refuses" 2 "refused the run settings.*--plant-grid 37"
                --config ${cfg}/quick_case_i.conf --scenario open --plant-grid 37 --out ${out}/refused)
host_sim_expect("verify rejects simpson case (ii)" 3 "rejected" --verify --config ${cfg}/case_ii_simpson.conf)
host_sim_expect("open loop run" 0 "wrote .*trace.csv"
                --config ${cfg}/quick_case_i.conf --scenario open --t-end 2 --out ${out}/open)
