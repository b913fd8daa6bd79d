cmake_minimum_required(VERSION 3.25)
project(pide_backstepping VERSION 0.2.0
        DESCRIPTION "Delay-compensating backstepping control for hyperbolic PIDEs"
        LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PideWarnings)
include(PideConfigVariant)

# Tests, benchmarks and install rules are on when this is the top-level
# project, off under a parent's add_subdirectory() or FetchContent.
option(PIDE_BUILD_TESTS "Build the test suites (ctest)" ${PROJECT_IS_TOP_LEVEL})
option(PIDE_BUILD_BENCH "Build the benchmarks in bench/" ${PROJECT_IS_TOP_LEVEL})
option(PIDE_BUILD_HOST_SIM "Build host_sim (off for the host generator of a cross build)" ON)
option(PIDE_INSTALL "Add the install rules (headers, tools, pideConfig.cmake, pide-firmware.pc)" ${PROJECT_IS_TOP_LEVEL})

# The firmware is header-only C++17 and builds for the host and for the target.
add_subdirectory(firmware)

if(CMAKE_CROSSCOMPILING)
  # Target build: only firmware programs; gains_gen is built for the host
  # (see cmake/PideGenerateGains.cmake).
  include(PideGenerateGains)
  if(PIDE_BUILD_TESTS)
    enable_testing()
    add_subdirectory(firmware/target)
  endif()
else()
  if(PIDE_BUILD_TESTS)
    enable_testing()
    enable_language(C)  # the C programs of the C-interface tests
    include(PideTesting)
  endif()
  # pide/project_version.hpp: the version gains_gen and host_sim print and write.
  configure_file(cmake/project_version.hpp.in generated/include/pide/project_version.hpp @ONLY)
  add_library(pide_project_version INTERFACE)
  add_library(pide::project_version ALIAS pide_project_version)
  target_include_directories(pide_project_version INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated/include>)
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

if(PIDE_INSTALL)
  include(PideInstall)
endif()
