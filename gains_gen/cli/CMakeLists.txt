# gains_gen: the command-line generator (see src/options.hpp for the usage).
add_executable(gains_gen src/main.cpp src/options.cpp)
target_link_libraries(gains_gen PRIVATE pide::gains_emit)
pide_host_options(gains_gen)
