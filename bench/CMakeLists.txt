# Benchmarks: each prints `name = value unit` lines, with its baselines measured
# in the same run. `cmake --build --preset default --target bench` builds and
# runs all of them; bench_<part> runs one.
add_custom_target(bench)

# pide_add_bench(<executable> <runner target>): the runner runs the executable
# and is part of `bench`.
function(pide_add_bench executable runner)
  add_custom_target(${runner} COMMAND ${executable} USES_TERMINAL VERBATIM)
  add_dependencies(${runner} ${executable})
  add_dependencies(bench ${runner})
endfunction()

add_subdirectory(firmware)
add_subdirectory(gains_gen)
if(PIDE_BUILD_HOST_SIM)
  add_subdirectory(host_sim)
endif()
