// pide/kernels.hpp - umbrella header of the kernel solver.
#pragma once

#include "pide/kernels/kernel_solution.hpp"
#include "pide/kernels/low_rank.hpp"
#include "pide/kernels/observer_gain.hpp"
#include "pide/kernels/outlet_fir.hpp"
#include "pide/kernels/outlet_observer.hpp"
#include "pide/kernels/plant.hpp"
#include "pide/kernels/solve.hpp"
#include "pide/kernels/tables.hpp"
