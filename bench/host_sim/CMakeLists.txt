# bench_plant: plant integrator throughput, dense and low-rank kernel, N = 400 and 1000.
# Run: cmake --build <dir> --target bench_host_sim
add_executable(bench_plant bench_plant.cpp)
target_link_libraries(bench_plant PRIVATE pide::sim)
pide_host_options(bench_plant)
pide_add_bench(bench_plant bench_host_sim)

# bench_paper: host_sim --paper's run set on one thread and on every core, outputs compared.
# Run: cmake --build <dir> --target bench_paper_run
add_executable(bench_paper bench_paper.cpp)
target_link_libraries(bench_paper PRIVATE pide::host_sim_cli)
target_compile_definitions(bench_paper PRIVATE PIDE_BENCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
pide_host_options(bench_paper)
pide_add_bench(bench_paper bench_paper_run)
