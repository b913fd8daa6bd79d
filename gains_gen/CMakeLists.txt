# gains_gen, by stage: the kernel solver (solver/), the configuration file and
# its languages (config/), the generation pipeline (pipeline/), the writers
# (emit/) and the command (cli/).
add_subdirectory(solver)
add_subdirectory(config)
add_subdirectory(pipeline)
add_subdirectory(emit)
add_subdirectory(cli)
