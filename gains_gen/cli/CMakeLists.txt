# gains_gen: the command-line generator (see src/options.hpp for the usage).
add_executable(gains_gen src/main.cpp src/options.cpp src/c_api_output.cpp)
target_link_libraries(gains_gen PRIVATE pide::gains_emit pide::project_version)
pide_host_options(gains_gen)
