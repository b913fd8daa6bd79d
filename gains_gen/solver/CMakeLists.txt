# pide::solver - the kernel solver (K, F, J, G by marching; docs/numerics.md sections 2-3),
# the Richardson-controlled automatic grid, the nominal kernel and the
# controller table sampling at the nodes of pide/layout.hpp.
add_library(pide_solver STATIC
  src/j_march.cpp
  src/k_march.cpp
  src/kernel_solution.cpp
  src/cross_builder.cpp
  src/low_rank.cpp
  src/observer_gain.cpp
  src/outlet_fir.cpp
  src/outlet_observer.cpp
  src/sampled_plant.cpp
  src/solve.cpp
  src/solve_auto.cpp
  src/tables.cpp)
add_library(pide::solver ALIAS pide_solver)
target_include_directories(pide_solver
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(pide_solver PUBLIC cxx_std_20)
target_link_libraries(pide_solver PUBLIC pide::firmware)
# `omp simd` reductions let the dot products vectorise without -ffast-math.
target_compile_options(pide_solver PRIVATE -fopenmp-simd)
pide_host_options(pide_solver)
