# bench_solver: solve times of pide::kernels (paper case (ii), general and
# low-rank paths, N = 100 .. 1000) and the fitted scaling exponent.
add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE pide::kernels)
pide_host_options(bench_solver)
add_custom_target(run_bench_solver COMMAND bench_solver USES_TERMINAL
  COMMENT "Solver benchmark (paper case (ii))")
add_dependencies(bench bench_solver)
