# host_sim tests: the plant against closed forms, the loop against the paper and NOTES.md.
pide_add_test(host_sim_plant_test SOURCES test_main.cpp plant_closed_form_test.cpp open_loop_test.cpp
              LIBS pide::sim)

pide_add_test(host_sim_loop_test SOURCES test_main.cpp scenarios_test.cpp verify_test.cpp sweep_test.cpp
              LIBS pide::sim)
target_compile_definitions(host_sim_loop_test PRIVATE
  PIDE_SIM_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  PIDE_SIM_PAPER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../configs")
