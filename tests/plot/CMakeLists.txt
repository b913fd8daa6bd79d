# Tests of pide::plot.
pide_add_test(test_host_sim_plot PREFIX "plot: "
  SOURCES test_text_format.cpp test_ticks.cpp test_axis.cpp
          test_decimate.cpp test_colour_scale.cpp test_grid_field.cpp test_svg_document.cpp
          test_charts.cpp
  LIBS pide::plot pide_test_xml_check)
