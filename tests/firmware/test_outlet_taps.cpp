// Taps per step of the generated outlet headers for the paper's cases at T = 0.01 and
// T = 0.001, against (2 + D2)/T + (2 + D1)/T: the outlet filter spans 1 + D2, the input
// filter 2 + D1 + T on the jump-corrected outlet z_k = y_k - (U_{k-N_o} - U_{k-N_o-1})/2,
// N_o = (1 + D1)/T, and the input ring holds the two lags of the jump.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <string>

#include "outlet_case_i.hpp"
#include "outlet_case_i_t001.hpp"
#include "outlet_case_ii.hpp"
#include "outlet_case_ii_t001.hpp"
#include "pide/outlet_controller.hpp"

namespace {

std::size_t steps(double seconds, double period_s) { return static_cast<std::size_t>(std::lround(seconds / period_s)); }

template <class Gains>
void check_taps(const char* name) {
    using Controller = pide::OutletController<Gains>;
    const double t = Gains::period_s;
    const std::size_t bound = steps(2.0 + Gains::state_delay_s, t) + steps(2.0 + Gains::input_delay_s, t);
    MESSAGE(std::string(name) << ": k_y " << Gains::outlet_filter_count << " + k_u " << Gains::input_filter_count
                              << " taps, " << Controller::kTapCount << " taps per step, bound " << bound
                              << ", jump lag " << Gains::outlet_jump_lag);
    CHECK(Controller::kTapCount <= bound);
    CHECK(Controller::kTapCount == Gains::outlet_filter_count + Gains::input_filter_count - 1);
    CHECK(Gains::outlet_filter_count == steps(1.0 + Gains::state_delay_s, t) + 1);
    CHECK(Gains::input_filter_count == steps(2.0 + Gains::input_delay_s, t) + 2);
    CHECK(Gains::outlet_jump_lag == steps(1.0 + Gains::input_delay_s, t));
    CHECK(Gains::outlet_jump_lag + 1 <= Controller::kInputTapCount);
}

}  // namespace

TEST_CASE("outlet feedback: taps per step within (2 + D2)/T + (2 + D1)/T, paper cases at T = 0.01 and 0.001") {
    check_taps<outlet_case_i::Gains>("case (i), T = 0.01");
    check_taps<outlet_case_ii::Gains>("case (ii), T = 0.01");
    check_taps<outlet_case_i_t001::Gains>("case (i), T = 0.001");
    check_taps<outlet_case_ii_t001::Gains>("case (ii), T = 0.001");
}
