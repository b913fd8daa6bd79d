# host_sim: plant simulator library (sim/), SVG plotting (plot/), CLI (cli/).
add_subdirectory(sim)
add_subdirectory(plot)
add_subdirectory(cli)
