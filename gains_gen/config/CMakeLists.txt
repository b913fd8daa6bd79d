# pide::gains_config: configuration file, expression language, table files,
# and the header / CSV / JSON writers of gains_gen (host, C++20).
add_library(pide_gains_config STATIC
  src/atomic_file.cpp
  src/config.cpp
  src/config_parser.cpp
  src/csv_writer.cpp
  src/digest.cpp
  src/expression.cpp
  src/generate.cpp
  src/header_writer.cpp
  src/number_format.cpp
  src/report_writer.cpp
  src/spline.cpp
  src/table_budget.cpp
  src/table_file.cpp)
add_library(pide::gains_config ALIAS pide_gains_config)
target_include_directories(pide_gains_config PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(pide_gains_config PUBLIC cxx_std_20)
target_link_libraries(pide_gains_config PUBLIC pide::kernels pide::firmware)
pide_host_options(pide_gains_config)
