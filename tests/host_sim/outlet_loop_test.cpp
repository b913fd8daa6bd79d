// Output feedback from the outlet sensor alone, closed through the host_sim plant
// (exact transport, held input with jump tracking, plant grid 400): the FIR form of
// observer + law (pide::solver::outlet_fir) as a host ControlLaw, and the explicit
// observer (pide::solver::OutletObserver) for comparison. Paper cases at T = 0.01,
// controller histories preloaded with the known initial data (U over [-D1, 0),
// y over [-D2, 0), older values 0).
#include "pide/solver.hpp"
#include "pide/sim/closed_loop.hpp"
#include "pide/sim/initial_state.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace {

constexpr double kPeriod = 0.01;
constexpr std::size_t kPlantGrid = 400;

struct Case {
    double d1, d2;
};

pide::solver::Plant kernel_plant(const Case& c) {
    pide::solver::Plant plant;
    plant.c = [](double x) { return std::sin(std::numbers::pi * x); };
    plant.f = [](double x, double y) { return std::exp(x + y * y); };
    plant.input_delay_s = c.d1;
    plant.state_delay_s = c.d2;
    return plant;
}

pide::sim::LoopSpec loop_spec(const Case& c, double t_end_s) {
    const pide::solver::Plant k = kernel_plant(c);
    pide::sim::LoopSpec spec;
    spec.plant = {k.c, k.f, c.d1, c.d2};
    spec.plant_grid = kPlantGrid;
    spec.period_s = kPeriod;
    spec.sensor_count = 2;  // the laws read only the outlet, samples.back()
    spec.initial = pide::sim::complete_initial_state({}, c.d1, c.d2);
    spec.t_end_s = t_end_s;
    spec.field_times = 2;
    spec.field_points = 2;
    return spec;
}

/// The FIR law with its two histories, newest first (index = lag); the outlet history holds
/// the filter's coordinates of the sample (jump-corrected z by default).
class FirLaw {
public:
    FirLaw(pide::solver::OutletFir fir, const pide::sim::InitialState& initial, const Case& c)
        : fir_(std::move(fir)), outlet_(fir_.k_y.size(), 0.0), input_(fir_.k_u.size(), 0.0) {
        const auto d1 = static_cast<std::size_t>(std::lround(c.d1 / kPeriod));
        const auto d2 = static_cast<std::size_t>(std::lround(c.d2 / kPeriod));
        // Before step 0, outlet_[l - 1] = y_{-l} (its z: the input older than D1 is 0, and
        // the jump lag N_o = 1 + D1 is older): the push of y_0 shifts it to lag l.
        for (std::size_t l = 1; l <= d2 && l < outlet_.size(); ++l)
            outlet_[l - 1] = initial.outlet_history(-static_cast<double>(l) * kPeriod);
        for (std::size_t l = 1; l <= d1 && l < input_.size(); ++l)
            input_[l] = initial.input_history(-static_cast<double>(l) * kPeriod);
    }

    double operator()(std::span<const double> samples) {
        outlet_.insert(outlet_.begin(), fir_.outlet_coordinate(samples.back(), input_.data()));
        outlet_.pop_back();
        const double u = fir_.control(outlet_.data(), input_.data());
        input_.insert(input_.begin() + 1, u);
        input_.pop_back();
        return u;
    }

private:
    pide::solver::OutletFir fir_;
    std::vector<double> outlet_;  ///< z_{k-l} after the push of z_k (before it: z_{k-1-l})
    std::vector<double> input_;   ///< [l] = U_{k-l}, l >= 1, during step k (slot 0 unused)
};

struct LoopFigures {
    double peak = 0.0;
    double after_finite_time = 0.0;  ///< ||u|| at 1 + t_F + 0.05, of the peak
    double at_end = 0.0;             ///< ||u||(t_end), of the peak
    double at_end_absolute = 0.0;
    double observer_error = -1.0;  ///< max |u - uh| over the observer nodes at t = 1.05 (explicit observer only)
};

double norm_at(const pide::sim::RunResult& result, double t_s) {
    for (const pide::sim::TraceRow& row : result.trace)
        if (std::abs(row.t_s - t_s) <= 0.5 * kPeriod) return row.u_norm;
    return std::nan("");
}

LoopFigures figures(const pide::sim::RunResult& result, const Case& c, double t_end_s) {
    LoopFigures f;
    f.peak = result.peak_norm;
    f.after_finite_time = norm_at(result, 1.0 + (1.0 + c.d1 + c.d2) + 0.05) / f.peak;
    f.at_end_absolute = norm_at(result, t_end_s);
    f.at_end = f.at_end_absolute / f.peak;
    return f;
}

struct Design {
    pide::solver::KernelSolution solution;
    pide::solver::ObserverGain gain;
};

Design design(const Case& c) {
    const pide::solver::Plant plant = kernel_plant(c);
    return {pide::solver::solve_auto(plant).solution,
            pide::solver::solve_observer_gain(plant, 4 * static_cast<std::size_t>(std::lround(1.0 / kPeriod)))};
}

LoopFigures run_fir(const Case& c, const pide::solver::OutletFir& fir, double t_end_s) {
    const pide::sim::LoopSpec spec = loop_spec(c, t_end_s);
    auto law = std::make_shared<FirLaw>(fir, spec.initial, c);
    const pide::sim::RunResult result =
        pide::sim::simulate(spec, [law](std::span<const double> s) { return (*law)(s); });
    return figures(result, c, t_end_s);
}

LoopFigures run_explicit(const Case& c, const Design& d, pide::Quadrature rule, pide::solver::OutletLawSampling law,
                         double t_end_s) {
    const pide::sim::LoopSpec spec = loop_spec(c, t_end_s);
    pide::solver::ObserverOptions options;
    options.law = law;
    options.outlet = pide::solver::OutletCoordinates::raw;  // the plant's y; the same observer as the FIR's
    auto observer = std::make_shared<pide::solver::OutletObserver>(d.solution, d.gain, kPeriod, rule, options);
    const pide::sim::InitialState initial = spec.initial;
    observer->preload(
        [&](std::size_t lag) {
            const double tau = -static_cast<double>(lag) * kPeriod;
            return tau >= -c.d1 - 1e-12 ? initial.input_history(tau) : 0.0;
        },
        [&](std::size_t lag) {
            const double tau = -static_cast<double>(lag) * kPeriod;
            return tau >= -c.d2 - 1e-12 ? initial.outlet_history(tau) : 0.0;
        });
    double observer_error = -1.0;
    const pide::sim::SampleObserver watch = [&](double t_s, const pide::sim::Plant& plant,
                                                const pide::sim::InputLine&) {
        if (std::abs(t_s - 1.05) <= 0.5 * kPeriod) {
            const auto estimate = observer->estimate();
            observer_error = 0.0;
            for (std::size_t i = 0; i < estimate.size(); ++i)
                observer_error =
                    std::max(observer_error, std::abs(plant.value_at(static_cast<double>(i) * kPeriod) - estimate[i]));
        }
        return true;
    };
    const pide::sim::RunResult result = pide::sim::simulate(
        spec, [observer](std::span<const double> s) { return observer->control(s.back()); }, watch);
    LoopFigures f = figures(result, c, t_end_s);
    f.observer_error = observer_error;
    return f;
}

/// The FIR cut extra_s past the bulk of each response, 1 + D2 (z) and 2 + D1 + T (U, with the
/// held input's jumps), for the comparison with shorter windows.
pide::solver::OutletFir truncated(pide::solver::OutletFir fir, const Case& c, double extra_s) {
    const auto y_length = static_cast<std::size_t>(std::lround((1.0 + c.d2 + extra_s) / kPeriod)) + 1;
    const auto u_length = static_cast<std::size_t>(std::lround((2.0 + c.d1 + extra_s) / kPeriod)) + 2;
    if (fir.k_y.size() > y_length) fir.k_y.resize(y_length);
    if (fir.k_u.size() > u_length) fir.k_u.resize(u_length);
    return fir;
}

}  // namespace

TEST_CASE("outlet feedback: FIR law in the host_sim loop, paper cases at T = 0.01 (plant grid 400)") {
    constexpr double kEnd = 30.0;
    using pide::solver::OutletLawSampling;
    for (const Case c : {Case{1.0, 2.0}, Case{2.0, 1.0}}) {
        const Design d = design(c);
        for (pide::Quadrature rule : {pide::Quadrature::trapezoid, pide::Quadrature::simpson_alt})
            for (OutletLawSampling law : {OutletLawSampling::hold, OutletLawSampling::firmware}) {
                pide::solver::FirOptions options;
                options.observer.law = law;
                const pide::solver::OutletFir fir =
                    pide::solver::outlet_fir(d.solution, d.gain, kPeriod, rule, options);
                const LoopFigures f = run_fir(c, fir, kEnd);
                const LoopFigures e = run_explicit(c, d, rule, law, kEnd);
                MESSAGE("D1 = " << c.d1 << ", D2 = " << c.d2 << ", rule " << static_cast<int>(rule) << ", "
                                << std::string(law == OutletLawSampling::hold ? "hold" : "firmware") << " law: FIR "
                                << fir.k_y.size() << " + " << fir.k_u.size() << " taps (" << fir.y_window.window_s
                                << " s, " << fir.u_window.window_s << " s; dropped " << fir.y_window.dropped_tail
                                << ", " << fir.u_window.dropped_tail << "): peak " << f.peak << ", at 1 + t_F + 0.05 "
                                << f.after_finite_time << " of peak, at t = 30 " << f.at_end
                                << " of peak; explicit observer: peak " << e.peak << ", " << e.after_finite_time << ", "
                                << e.at_end << ", max |u - uh| at t = 1.05 " << e.observer_error);
                // The firmware's sampling of the law (node values at t_k, U_k at lag 0) leaves a first-order
                // residual the hold sampling mostly removes (5.0e-3 / 1.4e-2 against 2.2e-3 / 2.4e-3).
                const double residual_bound = law == OutletLawSampling::hold ? 5e-3 : 2e-2;
                CHECK(f.after_finite_time <= residual_bound);
                CHECK(e.after_finite_time <= residual_bound);
                CHECK(f.at_end <= 1e-6);
                CHECK(e.at_end <= 1e-6);
                CHECK(e.observer_error <= 1e-3);
            }
    }
}

TEST_CASE("outlet feedback: FIR windows cut at their bulk (1 + D2 and 2 + D1 + T) plus 0, 0.25 and 1") {
    constexpr double kEnd = 30.0;
    for (const Case c : {Case{1.0, 2.0}, Case{2.0, 1.0}}) {
        const Design d = design(c);
        pide::solver::FirOptions uncut;
        uncut.tail_tolerance = 0.0;
        const pide::solver::OutletFir full =
            pide::solver::outlet_fir(d.solution, d.gain, kPeriod, pide::Quadrature::trapezoid, uncut);
        for (double extra : {0.0, 0.25, 1.0}) {
            const LoopFigures f = run_fir(c, truncated(full, c, extra), kEnd);
            MESSAGE("D1 = " << c.d1 << ", D2 = " << c.d2 << ", windows bulk + " << extra << ": at 1 + t_F + 0.05 "
                            << f.after_finite_time << " of peak, at t = 30 " << f.at_end);
            if (extra >= 1.0) CHECK(f.at_end <= 1e-6);
        }
    }
}
