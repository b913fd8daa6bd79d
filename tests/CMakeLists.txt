# pide_add_test() comes from cmake/PideTesting.cmake.
add_subdirectory(solver)
add_subdirectory(gains_gen)
add_subdirectory(firmware)
if(PIDE_BUILD_HOST_SIM)
  add_subdirectory(host_sim)
endif()
add_subdirectory(cmake_integration)
add_subdirectory(outlet_feedback)
