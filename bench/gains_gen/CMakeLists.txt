# bench_solver: solve times of pide::kernels (paper case (ii), general and
# low-rank paths, N = 100 .. 1000) and the fitted scaling exponent.
# Run: cmake --build <dir> --target bench_gains_gen
add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE pide::kernels)
pide_host_options(bench_solver)
pide_add_bench(bench_solver bench_gains_gen)
