# A firmware project against an installed pide: find_package(pide) and
# nothing else (no path into the repository, no tool variables). The gains
# come from the installed gains_gen and are verified by the installed
# host_sim; one program uses pide::Controller, one the C interface, and the
# same for an outlet-feedback plant (pide::OutletController).
#   -DCMAKE_PREFIX_PATH=<prefix> -DCONSUMER_CONFIG=<plant.conf> -DOUTLET_CONFIG=<outlet.conf>
cmake_minimum_required(VERSION 3.25)
project(pide_installed_consumer LANGUAGES C CXX)

find_package(pide 0.2 REQUIRED)
if(NOT EXISTS "${PIDE_CORTEX_M4F_TOOLCHAIN_FILE}")
  message(FATAL_ERROR "PIDE_CORTEX_M4F_TOOLCHAIN_FILE='${PIDE_CORTEX_M4F_TOOLCHAIN_FILE}' does not exist")
endif()

pide_generate_gains(plant_gains CONFIG "${CONSUMER_CONFIG}" VERIFY C_API C_PREFIX plant)

add_executable(consumer_cpp main.cpp)
target_link_libraries(consumer_cpp PRIVATE pide::plant_gains)
set_target_properties(consumer_cpp PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)

add_executable(consumer_c main.c)
target_link_libraries(consumer_c PRIVATE pide::plant_gains_c)
set_target_properties(consumer_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(consumer_c PRIVATE -Wall -Wextra -pedantic -Wconversion)

pide_generate_gains(outlet_gains CONFIG "${OUTLET_CONFIG}" C_API C_PREFIX outlet)
add_executable(consumer_outlet_cpp main_outlet.cpp)
target_link_libraries(consumer_outlet_cpp PRIVATE pide::outlet_gains)
set_target_properties(consumer_outlet_cpp PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
add_executable(consumer_outlet_c main_outlet.c)
target_link_libraries(consumer_outlet_c PRIVATE pide::outlet_gains_c)
set_target_properties(consumer_outlet_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(consumer_outlet_c PRIVATE -Wall -Wextra -pedantic -Wconversion)
