# gains_gen: kernel solver (solver/), configuration + expression parser and
# writers (config/), and the command-line generator (cli/).
add_subdirectory(solver)
add_subdirectory(config)
add_subdirectory(cli)
