// Output feedback from GENERATED headers (gains_gen at build time, pide_generate_gains):
// pide::OutletController<Gains> closes the loop through host_sim's plant (exact transport,
// held input, plant grid 400) for the paper's cases (i) and (ii) at T = 0.01, the
// controller preloaded with the known initial histories (U over [-D1, 0), y over
// [-D2, 0), older values 0). The state reaches zero at 1 + t_F = 2 + D1 + D2 up to the
// sampling residual, and decays after it.
//
// The filters weigh the jump-corrected outlet z_k = y_k - (U_{k-N_o} - U_{k-N_o-1})/2,
// N_o = (1 + D1)/T, which the controller forms from the raw sample: k_u then spans
// 2 + D1 + T (the held input's step that reaches the outlet 1 + D1 later is taken out of
// the outlet history instead of being tracked by the input filter for D2 more). The same
// tables in pide::RuntimeController (raw y in, z formed inside) give the same loop; the
// same tables with the ring fed raw y (no jump correction) do not.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "outlet_case_i.hpp"
#include "outlet_case_ii.hpp"
#include "pide/outlet_controller.hpp"
#include "pide/gains/config.hpp"
#include "pide/runtime_controller.hpp"
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/initial_state.hpp"
#include "pide/sim/loop_setup.hpp"

namespace {

// The headers: outlet feedback, one sensor, the filters over 1 + D2 and 2 + D1 + T (the bulk).
static_assert(outlet_case_i::feedback == pide::Feedback::outlet && outlet_case_ii::feedback == pide::Feedback::outlet);
static_assert(outlet_case_i::sensor_count == 1 && outlet_case_i::reconstruction_factor == 1 &&
              !outlet_case_i::source_correction);
static_assert(outlet_case_i::spatial_node_count == 0 && outlet_case_i::outlet_lag_count == 0 &&
              outlet_case_i::input_lag_count == 0);
static_assert(outlet_case_i::outlet_filter_count == (1 + 2) * 100 + 1 &&
              outlet_case_i::input_filter_count == (2 + 1) * 100 + 2);
static_assert(outlet_case_ii::outlet_filter_count == (1 + 1) * 100 + 1 &&
              outlet_case_ii::input_filter_count == (2 + 2) * 100 + 2);
static_assert(outlet_case_i::outlet_jump_lag == (1 + 1) * 100 && outlet_case_ii::outlet_jump_lag == (1 + 2) * 100);
static_assert(pide::OutletController<outlet_case_i::Gains>::kTapCount == 301 + 302 - 1);
static_assert(pide::OutletController<outlet_case_ii::Gains>::kTapCount == 201 + 402 - 1);
static_assert(pide::OutletController<outlet_case_i::Gains>::kOutletTapCount == outlet_case_i::k_y.size());

constexpr double kEnd = 30.0;

struct Figures {
    double peak = 0.0;
    double after_finite_time = 0.0;  ///< ||u|| at 1 + t_F + 0.05, of the peak
    double max_after = 0.0;          ///< max ||u|| from 1 + t_F + 0.05 to the end, of the peak
    double at_end = 0.0;             ///< ||u||(30), of the peak
};

/// The plant and the loop: the paper's c, f and initial data, delays as designed.
struct LoopCase {
    double d1 = 0.0, d2 = 0.0, period_s = 0.0;
    std::size_t plant_grid = 400;
};

template <class Gains>
constexpr LoopCase loop_case() {
    return {Gains::input_delay_s, Gains::state_delay_s, Gains::period_s, 400};
}

pide::sim::LoopSpec loop_spec(const LoopCase& c) {
    pide::sim::LoopSpec spec;
    spec.plant = {[](double x) { return std::sin(std::numbers::pi * x); },
                  [](double x, double y) { return std::exp(x + y * y); }, c.d1, c.d2};
    spec.plant_grid = c.plant_grid;
    spec.period_s = c.period_s;
    spec.sensor_count = 2;  // the controller reads the last, the outlet
    spec.initial = pide::sim::complete_initial_state({}, c.d1, c.d2);
    spec.t_end_s = kEnd;
    spec.field_times = 2;
    spec.field_points = 2;
    return spec;
}

/// Runs the loop with `controller` (step(y) and preload()), preloaded with the known past.
template <class Controller>
Figures run(Controller& controller, const LoopCase& c) {
    const pide::sim::LoopSpec spec = loop_spec(c);
    const pide::sim::InitialState& initial = spec.initial;
    const double t = c.period_s;
    using Scalar = typename Controller::scalar_type;
    controller.preload(
        [&](std::size_t lag) {
            const double tau = -static_cast<double>(lag) * t;
            return static_cast<Scalar>(tau >= -c.d1 - 1e-12 ? initial.input_history(tau) : 0.0);
        },
        [&](std::size_t lag) {
            const double tau = -static_cast<double>(lag) * t;
            return static_cast<Scalar>(tau >= -c.d2 - 1e-12 ? initial.outlet_history(tau) : 0.0);
        });
    const pide::sim::RunResult result = pide::sim::simulate(spec, [&](std::span<const double> samples) {
        return static_cast<double>(controller.step(static_cast<Scalar>(samples.back())));
    });
    const double after = 2.0 + c.d1 + c.d2 + 0.05;
    Figures f;
    f.peak = result.peak_norm;
    for (const pide::sim::TraceRow& row : result.trace) {
        if (std::abs(row.t_s - after) <= 0.5 * t) f.after_finite_time = row.u_norm / f.peak;
        if (row.t_s >= after - 0.5 * t) f.max_after = std::max(f.max_after, row.u_norm / f.peak);
        if (std::abs(row.t_s - kEnd) <= 0.5 * t) f.at_end = row.u_norm / f.peak;
    }
    return f;
}

/// RuntimeController<double> with the header's settings and filters, k_u cut to input_taps.
template <class Gains>
pide::RuntimeParameters parameters(std::size_t input_taps) {
    pide::RuntimeParameters p;
    static_cast<pide::GainsSettings&>(p) = pide::detail::header_settings<Gains>();
    p.k_y.assign(Gains::k_y.begin(), Gains::k_y.end());
    p.k_u.assign(Gains::k_u.begin(), Gains::k_u.begin() + static_cast<std::ptrdiff_t>(input_taps));
    p.input_filter_count = input_taps;
    // Direct sums of the same filters (the header's exponential form is for the full k_u).
    p.history_sums = pide::HistorySums::direct;
    p.outlet_history_words = p.input_history_words = 0;
    return p;
}

/// The header's filters on the raw outlet samples (no jump correction), written out here:
/// U_k (1 - k_u[0]) = sum k_y[l] y_{k-l} + sum_{l>=1} k_u[l] U_{k-l}.
template <class Gains>
class RawOutletLaw {
public:
    using scalar_type = double;
    template <class InputAtLag, class OutletAtLag>
    void preload(InputAtLag&& input_at_lag, OutletAtLag&& outlet_at_lag) {
        for (std::size_t l = 1; l < input_.size(); ++l) input_[l] = input_at_lag(l);
        for (std::size_t l = 1; l < outlet_.size(); ++l) outlet_[l - 1] = outlet_at_lag(l);
    }
    double step(double y) {
        outlet_.insert(outlet_.begin(), y);
        outlet_.pop_back();
        double sum = 0.0;
        for (std::size_t l = 0; l < outlet_.size(); ++l) sum += static_cast<double>(Gains::k_y[l]) * outlet_[l];
        for (std::size_t l = 1; l < input_.size(); ++l) sum += static_cast<double>(Gains::k_u[l]) * input_[l];
        const double u = sum / (1.0 - static_cast<double>(Gains::k_u[0]));
        input_.insert(input_.begin() + 1, u);
        input_.pop_back();
        return u;
    }

private:
    std::vector<double> outlet_ = std::vector<double>(Gains::outlet_filter_count, 0.0);  ///< y_{k-l} after the push
    std::vector<double> input_ = std::vector<double>(Gains::input_filter_count, 0.0);    ///< [l] = U_{k-l}, l >= 1
};

/// A RuntimeController with scalar_type, for run().
struct RuntimeLaw : pide::RuntimeController<double> {
    using scalar_type = double;
    using pide::RuntimeController<double>::RuntimeController;
    double step(double y) { return pide::RuntimeController<double>::step(&y); }
};

template <class Gains>
void check_case(const char* name) {
    auto controller = std::make_unique<pide::OutletController<Gains>>();
    const Figures f = run(*controller, loop_case<Gains>());
    MESSAGE(std::string(name) << ": OutletController from the generated header (" << Gains::outlet_filter_count << " + "
                              << Gains::input_filter_count << " taps): peak " << f.peak << ", at 1 + t_F + 0.05 "
                              << f.after_finite_time << " of peak, max after it " << f.max_after << ", at t = 30 "
                              << f.at_end);
    CHECK(f.after_finite_time <= 5e-3);
    CHECK(f.max_after <= 5e-3);
    CHECK(f.at_end <= 1e-6);

    // The same tables at run time (double arithmetic): the same loop.
    RuntimeLaw full(parameters<Gains>(Gains::input_filter_count));
    const Figures r = run(full, loop_case<Gains>());
    CHECK(r.after_finite_time == doctest::Approx(f.after_finite_time).epsilon(1e-2));
    CHECK(r.at_end <= 1e-6);

    // The same filters on the raw outlet y: the half jumps are then missing from the
    // outlet history (a 2 + D1 + D2 filter in (y, U) would track them), and the residual
    // after t_F grows again.
    RawOutletLaw<Gains> on_raw;
    const Figures c = run(on_raw, loop_case<Gains>());
    MESSAGE(std::string(name) << ": the same filters on raw y: at 1 + t_F + 0.05 " << c.after_finite_time
                              << " of peak, max after it " << c.max_after << ", at t = 30 " << c.at_end);
    CHECK(c.max_after >= 2.0 * f.max_after);
}

}  // namespace

TEST_CASE("outlet feedback: generated header, OutletController in the host_sim loop, paper case (i) at T = 0.01") {
    check_case<outlet_case_i::Gains>("case (i)");
}

TEST_CASE("outlet feedback: generated header, OutletController in the host_sim loop, paper case (ii) at T = 0.01") {
    check_case<outlet_case_ii::Gains>("case (ii)");
}

TEST_CASE("outlet feedback in host_sim: the run-time parameters carry the filters, the loop reads the outlet alone") {
    const pide::gains::Config config = pide::gains::load_config(PIDE_OUTLET_CASE_I_CONFIG);
    const pide::RuntimeParameters p = pide::sim::runtime_parameters(config);
    CHECK(p.feedback == pide::Feedback::outlet);
    REQUIRE(p.k_y.size() == outlet_case_i::k_y.size());
    REQUIRE(p.k_u.size() == outlet_case_i::k_u.size());
    for (std::size_t l = 0; l < p.k_y.size(); ++l) CHECK(static_cast<float>(p.k_y[l]) == outlet_case_i::k_y[l]);
    for (std::size_t l = 0; l < p.k_u.size(); ++l) CHECK(static_cast<float>(p.k_u[l]) == outlet_case_i::k_u[l]);
    const pide::RuntimeController<double> controller(p);
    CHECK(controller.tap_count() == outlet_case_i::k_y.size() + outlet_case_i::k_u.size() - 1);
    const pide::sim::LoopSpec spec = pide::sim::make_loop_spec(config, pide::sim::RunSettings{});
    CHECK(spec.sensor_count == 1);
    CHECK(spec.plant_grid == 400);
}

// The paper's period, T = 0.001 (plant grid 4000): about a minute, so run on request with
// `host_sim_outlet_header_test --no-skip -tc="*T = 0.001*"`.
TEST_CASE("outlet feedback: the paper's cases at T = 0.001, run-time tables of the same generation" * doctest::skip()) {
    for (const char* path : {PIDE_OUTLET_CASE_I_T001_CONFIG, PIDE_OUTLET_CASE_II_T001_CONFIG}) {
        const pide::gains::Config config = pide::gains::load_config(path);
        RuntimeLaw controller(pide::sim::runtime_parameters(config));
        const Figures f = run(controller, {config.input_delay_s, config.state_delay_s, config.period_s, 4000});
        MESSAGE("D1 = " << config.input_delay_s << ", D2 = " << config.state_delay_s
                        << ", T = 0.001: " << controller.outlet_tap_count() << " + " << controller.input_tap_count() + 1
                        << " taps: peak " << f.peak << ", at 1 + t_F + 0.05 " << f.after_finite_time
                        << " of peak, max after it " << f.max_after << ", at t = 30 " << f.at_end);
        CHECK(f.max_after <= 5e-4);
        CHECK(f.at_end <= 1e-6);
    }
}
