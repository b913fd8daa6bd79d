// Compiled by the tests of CMakeLists.txt against the generated outlet header of case (i):
// with PIDE_STATE_CONTROLLER it must NOT compile (pide::Controller refuses an outlet
// header with a static_assert naming OutletController); without, it must compile cleanly.
#include "outlet_case_i.hpp"
#include "pide/controller.hpp"
#include "pide/outlet_controller.hpp"

#ifdef PIDE_STATE_CONTROLLER
pide::Controller<outlet_case_i::Gains> controller;
#else
pide::OutletController<outlet_case_i::Gains> controller;
#endif

float step(float y) { return controller.step(y); }
