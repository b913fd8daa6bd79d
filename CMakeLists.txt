cmake_minimum_required(VERSION 3.25)
project(pide_backstepping VERSION 0.1.0
        DESCRIPTION "Delay-compensating backstepping control for hyperbolic PIDEs"
        LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PideWarnings)

option(PIDE_BUILD_TESTS "Build the test suites (ctest)" ON)
option(PIDE_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(PIDE_BUILD_HOST_SIM "Build host_sim (off for the host generator of a cross build)" ON)

# The firmware is header-only C++17 and builds for the host and for the target.
add_subdirectory(firmware)

if(CMAKE_CROSSCOMPILING)
  # Target build: only firmware programs; gains_gen is built for the host
  # (see cmake/PideGenerateGains.cmake).
  include(PideGenerateGains)
  enable_testing()
  add_subdirectory(firmware/target)
else()
  if(PIDE_BUILD_TESTS)
    enable_testing()
    include(PideTesting)
  endif()
  add_subdirectory(gains_gen)
  include(PideGenerateGains)
  if(PIDE_BUILD_HOST_SIM)
    add_subdirectory(host_sim)
  endif()
  if(PIDE_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
  if(PIDE_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
endif()
