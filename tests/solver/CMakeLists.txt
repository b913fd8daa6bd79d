# Tests of pide::solver: reference values, identities, convergence order,
# independent solutions, the low-rank path and the table sampling.
pide_add_test(test_solver
  SOURCES test_convergence.cpp test_identities.cpp test_independent_f0.cpp test_independent_picard.cpp test_low_rank.cpp
          test_reference.cpp test_tables.cpp test_auto_grid.cpp test_arbitrary_delays.cpp test_cross_approximation.cpp
  LIBS pide::solver)

# Output feedback: the observer gain P, the discrete outlet observer and its FIR form.
pide_add_test(test_outlet
  SOURCES test_observer_gain.cpp test_observer_error.cpp test_outlet_fir.cpp
  LIBS pide::solver)
