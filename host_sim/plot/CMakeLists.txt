# pide::plot - dependency-free SVG charts (line charts with linear/log axes,
# colour maps with a colour bar, 3-D surfaces) used by the host_sim command line.
add_library(pide_plot
  src/text_format.cpp
  src/ticks.cpp
  src/axis.cpp
  src/svg_document.cpp
  src/decimate.cpp
  src/colour_scale.cpp
  src/chart_frame.cpp
  src/grid_field.cpp
  src/line_chart.cpp
  src/colour_map_chart.cpp
  src/surface_chart.cpp)
add_library(pide::plot ALIAS pide_plot)
target_include_directories(pide_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(pide_plot PUBLIC cxx_std_20)
pide_host_options(pide_plot)
