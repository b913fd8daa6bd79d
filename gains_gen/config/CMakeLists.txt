# pide::gains_config - the configuration stage of gains_gen: the `key = value`
# file, the expression language, splines and table files (host, C++20).
add_library(pide_gains_config STATIC
  src/config.cpp
  src/config_keys.cpp
  src/config_parser.cpp
  src/key_reader.cpp
  src/law_keys.cpp
  src/limit_keys.cpp
  src/plant_keys.cpp
  src/solver_keys.cpp
  src/observer_grid.cpp
  src/expression.cpp
  src/namespace_name.cpp
  src/nearest_name.cpp
  src/spline.cpp
  src/table_file.cpp)
add_library(pide::gains_config ALIAS pide_gains_config)
target_include_directories(pide_gains_config PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(pide_gains_config PUBLIC cxx_std_20)
target_link_libraries(pide_gains_config PUBLIC pide::solver pide::firmware PRIVATE pide::gains_text)
pide_host_options(pide_gains_config)
