# bench_plant: plant integrator throughput (`cmake --build <dir> --target bench`, then run it).
add_executable(bench_plant bench_plant.cpp)
target_link_libraries(bench_plant PRIVATE pide::sim)
pide_host_options(bench_plant)
add_dependencies(bench bench_plant)
