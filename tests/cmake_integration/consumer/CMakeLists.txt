# A firmware project outside this repository's build: it includes
# PideGenerateGains from the repository's cmake/ folder and generates and
# verifies its gains with a prebuilt gains_gen and host_sim.
#   -DPIDE_SOURCE_DIR=<repository> -DCONSUMER_CONFIG=<plant.conf>
#   -DPIDE_GAINS_GEN_EXECUTABLE=<gains_gen> -DPIDE_HOST_SIM_EXECUTABLE=<host_sim>
cmake_minimum_required(VERSION 3.25)
project(pide_consumer LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${PIDE_SOURCE_DIR}/cmake")
include(PideGenerateGains)

pide_generate_gains(consumer_gains CONFIG "${CONSUMER_CONFIG}" HEADER_NAME consumer_gains.hpp VERIFY)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pide::consumer_gains)
set_target_properties(consumer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(consumer PRIVATE -Wall -Wextra -Werror -Wconversion -Wshadow -Wdouble-promotion)
