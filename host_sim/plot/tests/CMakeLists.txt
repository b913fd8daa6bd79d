# Tests of pide::plot, registered here because tests/ is configured after host_sim/.
# host_sim/ is added before the top level calls enable_testing(), so when
# testing is not yet on, enable it for this directory and link this
# directory's test file into the top-level one.
if(NOT CMAKE_TESTING_ENABLED)
  enable_testing()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/ctest_link.cmake "subdirs(\"${CMAKE_CURRENT_BINARY_DIR}\")\n")
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY TEST_INCLUDE_FILES
               ${CMAKE_CURRENT_BINARY_DIR}/ctest_link.cmake)
endif()
find_package(doctest REQUIRED)
include(doctest)
add_executable(test_host_sim_plot
  test_main.cpp
  xml_check.cpp
  test_text_format.cpp
  test_ticks.cpp
  test_axis.cpp
  test_decimate.cpp
  test_colour_scale.cpp
  test_grid_field.cpp
  test_svg_document.cpp
  test_charts.cpp)
target_link_libraries(test_host_sim_plot PRIVATE doctest::doctest pide::plot)
target_compile_definitions(test_host_sim_plot PRIVATE DOCTEST_CONFIG_SUPER_FAST_ASSERTS)
pide_host_options(test_host_sim_plot)
doctest_discover_tests(test_host_sim_plot TEST_PREFIX "plot: " ADD_LABELS 0)
