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

# consumer_<kind>cpp and consumer_<kind>c: the same steps through the C++ class and the C interface.
function(consumer_pair kind gains cpp_source c_source)
  add_executable(consumer_${kind}cpp ${cpp_source})
  target_link_libraries(consumer_${kind}cpp PRIVATE pide::${gains})
  set_target_properties(consumer_${kind}cpp PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
  add_executable(consumer_${kind}c ${c_source})
  target_link_libraries(consumer_${kind}c PRIVATE pide::${gains}_c)
  set_target_properties(consumer_${kind}c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(consumer_${kind}c PRIVATE -Wall -Wextra -pedantic -Wconversion)
endfunction()
consumer_pair("" plant_gains main.cpp main.c)

pide_generate_gains(outlet_gains CONFIG "${OUTLET_CONFIG}" C_API C_PREFIX outlet)
consumer_pair(outlet_ outlet_gains main_outlet.cpp main_outlet.c)
