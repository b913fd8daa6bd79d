# host_sim command line: single runs, the paper's experiment set, verification
# and delay-mismatch sweeps. The logic is a library (pide::host_sim_cli) so the
# tests can call it; host_sim itself is a thin main().
add_library(pide_host_sim_cli
  src/app.cpp
  src/csv_output.cpp
  src/fault_spec.cpp
  src/index_page.cpp
  src/modes.cpp
  src/options.cpp
  src/outlet_section.cpp
  src/output_set.cpp
  src/paper_experiments.cpp
  src/paper_figures.cpp
  src/run_outputs.cpp
  src/run_plots.cpp
  src/run_summary.cpp
  src/sweep_mode.cpp
  src/sweep_outputs.cpp)
add_library(pide::host_sim_cli ALIAS pide_host_sim_cli)
target_include_directories(pide_host_sim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(pide_host_sim_cli PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(pide_host_sim_cli PUBLIC pide::sim pide::plot pide::gains_config pide::gains_text
  Threads::Threads PRIVATE pide::project_version)
pide_host_options(pide_host_sim_cli)

add_executable(host_sim src/main.cpp)
add_executable(pide::host_sim ALIAS host_sim)
target_link_libraries(host_sim PRIVATE pide::host_sim_cli)
pide_host_options(host_sim)

# `cmake --build <dir> --target paper`: the paper's experiment set into <dir>/paper.
# The gain tables of both cases, state and outlet feedback (header, CSV, report),
# go into <dir>/paper/gains.
set(paper_dir ${CMAKE_BINARY_DIR}/paper)
set(paper_gains_commands "")
foreach(paper_case IN ITEMS i ii i_outlet ii_outlet)
  set(paper_config ${PROJECT_SOURCE_DIR}/configs/paper_case_${paper_case}.conf)
  list(APPEND paper_gains_commands
    COMMAND gains_gen --config ${paper_config} --out ${paper_dir}/gains/paper_case_${paper_case}.hpp
            --csv ${paper_dir}/gains/case_${paper_case} --report ${paper_dir}/gains/case_${paper_case}.json)
endforeach()
add_custom_target(paper
  COMMAND ${CMAKE_COMMAND} -E make_directory ${paper_dir}/gains
  ${paper_gains_commands}
  COMMAND host_sim --paper --out ${paper_dir} --configs ${PROJECT_SOURCE_DIR}/configs
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  COMMENT "host_sim --paper: writing ${CMAKE_BINARY_DIR}/paper/index.html")
