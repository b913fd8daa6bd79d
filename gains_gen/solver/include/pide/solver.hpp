// pide/solver.hpp - umbrella header of the kernel solver.
#pragma once

#include "pide/solver/kernel_solution.hpp"
#include "pide/solver/low_rank.hpp"
#include "pide/solver/observer_gain.hpp"
#include "pide/solver/outlet_fir.hpp"
#include "pide/solver/outlet_observer.hpp"
#include "pide/solver/plant.hpp"
#include "pide/solver/solve.hpp"
#include "pide/solver/tables.hpp"
