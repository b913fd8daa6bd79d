# bench_plant: plant integrator throughput, dense and low-rank kernel, N = 400 and 1000.
# Run: cmake --build <dir> --target bench_host_sim
add_executable(bench_plant bench_plant.cpp)
target_link_libraries(bench_plant PRIVATE pide::sim)
pide_host_options(bench_plant)
pide_add_bench(bench_plant bench_host_sim)
