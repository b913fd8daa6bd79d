# host_sim: plant simulator library (sim/), SVG plotting (plot/), CLI (cli/).
set(PIDE_HOST_CONVERSION_WARNINGS ON)
add_subdirectory(sim)
add_subdirectory(plot)
add_subdirectory(cli)
