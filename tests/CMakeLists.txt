# Every test suite, one folder per part; helpers shared by several suites are
# in support/. pide_add_test() comes from cmake/PideTesting.cmake.
add_subdirectory(support)
add_subdirectory(solver)
add_subdirectory(gains_gen)
add_subdirectory(firmware)
if(PIDE_BUILD_HOST_SIM)
  add_subdirectory(host_sim)
  add_subdirectory(plot)
  add_subdirectory(host_sim_cli)
endif()
add_subdirectory(cmake_integration)
add_subdirectory(style)
