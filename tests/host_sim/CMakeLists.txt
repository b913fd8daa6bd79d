# host_sim tests: the plant against closed forms, the loop against the paper and NOTES.md.
pide_add_test(host_sim_plant_test SOURCES test_main.cpp plant_closed_form_test.cpp open_loop_test.cpp
              LIBS pide::sim)
