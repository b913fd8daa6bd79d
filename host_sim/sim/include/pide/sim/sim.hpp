// pide/sim/sim.hpp - the simulator library in one include: runs, verify, sweep.
#pragma once

#include "pide/sim/closed_loop.hpp"
#include "pide/sim/initial_state.hpp"
#include "pide/sim/plant.hpp"
#include "pide/sim/plant_grid.hpp"
#include "pide/sim/run.hpp"
#include "pide/sim/sweep.hpp"
#include "pide/sim/verify.hpp"
