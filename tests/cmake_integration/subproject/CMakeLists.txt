# A parent project with this repository as a subproject (add_subdirectory),
# checked at configure time: the repository's tests, benchmarks and install
# rules are off, warnings are not errors, and the parent can call
# pide_generate_gains() on the subproject's gains_gen and host_sim.
#   -DPIDE_SOURCE_DIR=<repository> -DCONSUMER_CONFIG=<plant.conf>
cmake_minimum_required(VERSION 3.25)
project(pide_parent LANGUAGES CXX)

add_subdirectory("${PIDE_SOURCE_DIR}" pide)

foreach(option IN ITEMS PIDE_BUILD_TESTS PIDE_BUILD_BENCH PIDE_INSTALL PIDE_WARNINGS_AS_ERRORS)
  if(${option})
    message(FATAL_ERROR "${option} is ON in a subproject")
  endif()
endforeach()
foreach(target IN ITEMS firmware_tests pide_doctest_main bench_firmware)
  if(TARGET ${target})
    message(FATAL_ERROR "the subproject defines its test or benchmark target ${target}")
  endif()
endforeach()
if(NOT TARGET gains_gen OR NOT TARGET host_sim OR NOT TARGET pide::firmware)
  message(FATAL_ERROR "the subproject lacks gains_gen, host_sim or pide::firmware")
endif()

pide_generate_gains(parent_gains CONFIG "${CONSUMER_CONFIG}" VERIFY C_API C_PREFIX parent)
add_executable(parent_firmware parent.cpp)
target_link_libraries(parent_firmware PRIVATE pide::parent_gains_c)
get_target_property(generated parent_gains PIDE_GAINS_HEADER)
message(STATUS "subproject: defaults ok, gains header ${generated}")
