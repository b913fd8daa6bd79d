# Benchmarks: each prints `name = value unit` lines; run with `cmake --build <dir> --target bench`.
add_custom_target(bench)
add_subdirectory(firmware)
add_subdirectory(gains_gen)
if(PIDE_BUILD_HOST_SIM)
  add_subdirectory(host_sim)
endif()
