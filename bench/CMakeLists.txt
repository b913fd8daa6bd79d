# Benchmarks: each prints `name = value unit` lines; run with `cmake --build <dir> --target bench`.
add_custom_target(bench)
add_subdirectory(firmware)
add_subdirectory(gains_gen)
add_subdirectory(host_sim)
