# bench_solver: solve times of pide::solver (paper case (ii), general and
# low-rank paths, N = 100 .. 1000) and the fitted scaling exponent.
# Run: cmake --build <dir> --target bench_gains_gen
add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE pide::solver)
pide_host_options(bench_solver)
pide_add_bench(bench_solver bench_gains_gen)

# bench_generate: the whole gains_gen process against the same generation warm in-process
# (paper case (ii), grid = 1000). Run: cmake --build <dir> --target bench_gains_gen_process
add_executable(bench_generate bench_generate.cpp)
target_link_libraries(bench_generate PRIVATE pide::gains_pipeline pide::gains_config)
target_compile_definitions(bench_generate PRIVATE PIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PIDE_GAINS_GEN="$<TARGET_FILE:gains_gen>")
add_dependencies(bench_generate gains_gen)
pide_host_options(bench_generate)
pide_add_bench(bench_generate bench_gains_gen_process)

# bench_history_fit: gains_gen with history_sums = exponential against direct, the four paper
# configurations. Run: cmake --build <dir> --target bench_gains_gen_history_fit
add_executable(bench_history_fit bench_history_fit.cpp)
target_compile_definitions(bench_history_fit PRIVATE PIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PIDE_GAINS_GEN="$<TARGET_FILE:gains_gen>")
add_dependencies(bench_history_fit gains_gen)
pide_host_options(bench_history_fit)
pide_add_bench(bench_history_fit bench_gains_gen_history_fit)
