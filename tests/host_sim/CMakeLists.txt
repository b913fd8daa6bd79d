# host_sim tests: the plant against closed forms, the loop against the paper and docs/numerics.md.
pide_add_test(host_sim_plant_test SOURCES test_plant_closed_form.cpp test_open_loop.cpp test_delay_lines.cpp
              test_plant_grid.cpp
              LIBS pide::sim)
target_compile_definitions(host_sim_plant_test PRIVATE
  PIDE_SIM_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_SIM_PAPER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../configs")

pide_add_test(host_sim_loop_test SOURCES test_scenarios.cpp test_verify.cpp test_sweep.cpp test_sample_faults.cpp
              LIBS pide::sim)
target_compile_definitions(host_sim_loop_test PRIVATE
  PIDE_SIM_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_SIM_PAPER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../configs")

# The state-feedback law at the middle of the hold: its parts and its order in the loop.
pide_add_test(host_sim_hold_midpoint_test SOURCES test_hold_midpoint.cpp LIBS pide::sim)
target_compile_definitions(host_sim_hold_midpoint_test PRIVATE
  PIDE_SIM_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_SIM_PAPER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../configs")

# Host-in-the-loop: headers generated at build time, pide::Controller<Gains> in the loop.
pide_generate_gains(sim_case_i_t010_gains CONFIG configs/case_i_t010.conf)
pide_generate_gains(sim_case_ii_t010_gains CONFIG configs/case_ii_t010.conf)
pide_generate_gains(paper_case_i_gains CONFIG ../../configs/paper_case_i.conf)
pide_generate_gains(paper_case_ii_gains CONFIG ../../configs/paper_case_ii.conf)
pide_add_test(host_sim_hil_test SOURCES test_host_in_the_loop.cpp
              LIBS pide::sim pide::sim_case_i_t010_gains pide::sim_case_ii_t010_gains
                   pide::paper_case_i_gains pide::paper_case_ii_gains)
target_compile_definitions(host_sim_hil_test PRIVATE
  PIDE_SIM_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_SIM_PAPER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../configs")

# Output feedback from the outlet sensor: the FIR form of observer + law and the explicit observer in the loop.
pide_add_test(host_sim_outlet_test SOURCES outlet_loop_test.cpp LIBS pide::sim)

# The reference observer beside the loop: error dynamics, second order, outlet noise.
pide_add_test(host_sim_reference_observer_test SOURCES reference_observer_test.cpp outlet_host_loop_test.cpp
              LIBS pide::sim)
target_compile_definitions(host_sim_reference_observer_test PRIVATE
  PIDE_SIM_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_SIM_PAPER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../configs")

# The state law's error budget: each term sampled or exact, at t_k or at t_k + T/2.
add_library(pide_law_budget STATIC law_budget.cpp)
target_link_libraries(pide_law_budget PUBLIC pide::sim)
target_include_directories(pide_law_budget PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
pide_host_options(pide_law_budget)
add_executable(state_law_budget state_law_budget_main.cpp)
target_link_libraries(state_law_budget PRIVATE pide_law_budget)
pide_host_options(state_law_budget)
pide_add_test(host_sim_law_budget_test SOURCES test_law_budget.cpp LIBS pide_law_budget)
target_compile_definitions(host_sim_law_budget_test PRIVATE
  PIDE_SIM_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_SIM_PAPER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../configs")

# Output feedback through a generated header: pide::OutletController with the paper's
# cases at T = 0.01 (headers of tests/firmware, from its data/) in the host_sim loop, and
# the run-time parameters of the same configurations.
set(outlet_header_configs "${PROJECT_SOURCE_DIR}/tests/firmware/data")
pide_add_test(host_sim_outlet_header_test SOURCES outlet_header_loop_test.cpp
              LIBS pide::sim pide::firmware_host pide::firmware_outlet_case_i pide::firmware_outlet_case_ii)
target_compile_definitions(host_sim_outlet_header_test PRIVATE
  PIDE_OUTLET_CASE_I_CONFIG="${outlet_header_configs}/outlet_case_i.conf"
  PIDE_OUTLET_CASE_I_T001_CONFIG="${outlet_header_configs}/outlet_case_i_t001.conf"
  PIDE_OUTLET_CASE_II_T001_CONFIG="${outlet_header_configs}/outlet_case_ii_t001.conf")
