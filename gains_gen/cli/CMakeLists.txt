# gains_gen: the command-line generator (usage: src/options.cpp). The command
# is a library (pide::gains_cli, pide/gains_cli/app.hpp) so that tests can run
# it in-process; gains_gen itself is a thin main().
add_library(pide_gains_cli STATIC src/app.cpp src/options.cpp src/c_api_output.cpp)
add_library(pide::gains_cli ALIAS pide_gains_cli)
target_include_directories(pide_gains_cli PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(pide_gains_cli PUBLIC pide::gains_emit pide::project_version)
pide_host_options(pide_gains_cli)

add_executable(gains_gen src/main.cpp src/large_blocks.cpp)
target_link_libraries(gains_gen PRIVATE pide::gains_cli)
pide_host_options(gains_gen)
