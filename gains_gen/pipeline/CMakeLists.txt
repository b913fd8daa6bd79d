# pide::gains_pipeline - the generation stage of gains_gen: configuration ->
# table budget -> kernels -> controller tables and the source-term correction.
add_library(pide_gains_pipeline STATIC
  src/exponential_fit.cpp
  src/generate.cpp
  src/history_cost.cpp
  src/history_sums.cpp
  src/table_budget.cpp)
add_library(pide::gains_pipeline ALIAS pide_gains_pipeline)
target_include_directories(pide_gains_pipeline PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(pide_gains_pipeline PUBLIC cxx_std_20)
target_link_libraries(pide_gains_pipeline PUBLIC pide::gains_config pide::solver pide::firmware
                      PRIVATE pide::gains_text)
pide_host_options(pide_gains_pipeline)
