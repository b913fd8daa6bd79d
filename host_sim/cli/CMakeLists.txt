# host_sim command line: single runs, the paper's experiment set, verification
# and delay-mismatch sweeps. The logic is a library (pide::host_sim_cli) so the
# tests can call it; host_sim itself is a thin main().
add_library(pide_host_sim_cli
  src/app.cpp
  src/csv_output.cpp
  src/fault_spec.cpp
  src/index_page.cpp
  src/modes.cpp
  src/option_values.cpp
  src/options.cpp
  src/outlet_section.cpp
  src/output_set.cpp
  src/paper_experiments.cpp
  src/paper_figures.cpp
  src/pil_load.cpp
  src/run_outputs.cpp
  src/run_plots.cpp
  src/run_summary.cpp
  src/sweep_mode.cpp
  src/sweep_outputs.cpp
  src/target_section.cpp)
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
# The section "On the target" (target_section.hpp) runs the PIL images built by
# the cross project firmware/target/pil_paper into <dir>/paper_pil, when the
# Cortex-M4F toolchain and qemu-system-arm are installed; without them the page
# says the section was skipped.
find_program(PIDE_PAPER_ARM_CXX arm-none-eabi-g++)
find_program(PIDE_QEMU_SYSTEM_ARM qemu-system-arm)
set(paper_pil_arguments "")
if(PIDE_PAPER_ARM_CXX AND PIDE_QEMU_SYSTEM_ARM)
  include(ExternalProject)
  set(paper_pil_dir ${CMAKE_BINARY_DIR}/paper_pil)
  ExternalProject_Add(pide_paper_pil_images
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/firmware/target/pil_paper
    BINARY_DIR ${paper_pil_dir}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi-cortex-m4f.cmake
               -DCMAKE_BUILD_TYPE=Release -DPIDE_GAINS_GEN_EXECUTABLE=$<TARGET_FILE:gains_gen>
               -DPIDE_WARNINGS_AS_ERRORS=${PIDE_WARNINGS_AS_ERRORS}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    EXCLUDE_FROM_ALL ON
    DEPENDS gains_gen)
  set(paper_pil_arguments --pil-images ${paper_pil_dir})
else()
  message(STATUS "paper page: the section \"On the target\" will be skipped (needs arm-none-eabi-g++ and "
                 "qemu-system-arm)")
endif()
add_custom_target(paper
  COMMAND ${CMAKE_COMMAND} -E make_directory ${paper_dir}/gains
  ${paper_gains_commands}
  COMMAND host_sim --paper --out ${paper_dir} --configs ${PROJECT_SOURCE_DIR}/configs ${paper_pil_arguments}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  COMMENT "host_sim --paper: writing ${CMAKE_BINARY_DIR}/paper/index.html")
if(TARGET pide_paper_pil_images)
  add_dependencies(paper pide_paper_pil_images)
endif()
