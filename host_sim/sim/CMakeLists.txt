# pide::sim - plant simulator, closed loop with the firmware controller, verify and sweep.
add_library(pide_sim
  src/closed_loop.cpp
  src/initial_state.cpp
  src/input_line.cpp
  src/kernel_factors.cpp
  src/loop_setup.cpp
  src/measured_outlet.cpp
  src/nominal_law.cpp
  src/outlet_line.cpp
  src/outlet_noise.cpp
  src/pil_target.cpp
  src/plant.cpp
  src/plant_grid.cpp
  src/reference_observer.cpp
  src/run.cpp
  src/run_pil.cpp
  src/sample_faults.cpp
  src/sweep.cpp
  src/verify.cpp
)
add_library(pide::sim ALIAS pide_sim)
target_include_directories(pide_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(pide_sim PUBLIC cxx_std_20)
target_link_libraries(pide_sim PUBLIC pide::firmware_host pide::solver pide::gains_pipeline PRIVATE pide::gains_text pide::gains_emit)
pide_host_options(pide_sim)
# The dense plant step is a chain of dot products (plant.cpp, eight partial sums):
# -O3 lets the compiler vectorise them in every build type (no -ffast-math).
set_source_files_properties(src/plant.cpp PROPERTIES COMPILE_OPTIONS "-O3")
