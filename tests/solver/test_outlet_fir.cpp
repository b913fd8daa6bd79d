// The FIR form of observer + law against an explicit observer and law written here:
// the same discretisation (trapezoid along the characteristics of the CFL-1 grid,
// trapezoid integral in y over cells with the held input's jumps at the nodes, the law's
// rule on the estimate), but each implicit time level is solved by fixed-point iteration
// instead of the sweep, the integral is summed cell by cell, and the law's weights are
// taken from the rule weights directly. The reference takes the raw outlet sample y_k
// or the jump-corrected z_k = y_k - (U_{k-N-d1} - U_{k-N-d1-1})/2 (it adds the half jump
// back), and its law reads the outlet's newer side or its mean at the one lag where
// they differ.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "pide/quadrature.hpp"
#include "plants.hpp"

namespace {

using pide::solver::FirOptions;
using pide::solver::KernelSolution;
using pide::solver::ObserverGain;
using pide::solver::OutletFir;

using pide::solver::OutletCoordinates;
using pide::solver::OutletLawSampling;

/// The reference's coordinates: what advance() takes, and what the law reads where the
/// raw law reads the outlet's newer side.
struct Coordinates {
    OutletCoordinates outlet = OutletCoordinates::jump_corrected;
    bool law_on_means = true;
};

/// Samples by absolute step m (0 before step 0 and past the newest).
class History {
public:
    void push(double value) { values_.push_back(value); }
    double operator()(long m) const {
        return m >= 0 && m < static_cast<long>(values_.size()) ? values_[static_cast<std::size_t>(m)] : 0.0;
    }
    long newest() const { return static_cast<long>(values_.size()) - 1; }

private:
    std::vector<double> values_;
};

class ExplicitObserverLaw {
public:
    ExplicitObserverLaw(const pide::solver::Plant& plant, const KernelSolution& solution, const ObserverGain& gain,
                        std::size_t grid, pide::Quadrature rule, OutletLawSampling law, Coordinates coordinates = {})
        : n_(grid), t_(1.0 / static_cast<double>(grid)), law_(law), coordinates_(coordinates) {
        d1_ = std::lround(plant.input_delay_s * static_cast<double>(n_));
        d2_ = std::lround(plant.state_delay_s * static_cast<double>(n_));
        const std::size_t ratio = gain.grid() / n_;
        for (std::size_t i = 0; i <= n_; ++i) {
            const double x = static_cast<double>(i) * t_;
            c_.push_back(plant.c(x));
            p_.push_back(gain.injection_node(i * ratio));
            spatial_.push_back(t_ * pide::quadrature::rule_weight(rule, n_, i) * solution.j1(x));
            for (std::size_t j = 0; j <= n_; ++j) f_.push_back(plant.f(x, static_cast<double>(j) * t_));
        }
        const auto d1 = static_cast<std::size_t>(d1_), d2 = static_cast<std::size_t>(d2_);
        for (std::size_t l = 0; l <= d2; ++l)
            outlet_.push_back(t_ * pide::quadrature::rule_weight(rule, d2, l) *
                              solution.g1(1.0 - static_cast<double>(l) * t_ / plant.state_delay_s) /
                              plant.state_delay_s);
        for (std::size_t l = 0; l <= d1; ++l)
            input_.push_back(t_ * pide::quadrature::rule_weight(rule, d1, l) *
                             solution.j0(static_cast<double>(l) * t_ / plant.input_delay_s));
        uh_.assign(n_ + 1, 0.0);
        source_.assign(n_ + 1, 0.0);
    }

    /// y_k (or z_k) and U_k given; returns the law's value at t_k with U_k where the law reads it.
    double advance(double sample, double u) {
        us_.push(u);
        const long k = us_.newest();
        const double y = coordinates_.outlet == OutletCoordinates::jump_corrected ? sample + 0.5 * jump(k, n_) : sample;
        ys_.push(y);
        level(k, y, false, uh_, source_);
        if (law_ == OutletLawSampling::firmware) {
            double value = 0.0;
            for (std::size_t i = 0; i <= n_; ++i) value += spatial_[i] * uh_[i];
            const double side = coordinates_.law_on_means ? 0.5 : 0.0;
            for (long l = 0; l <= d2_; ++l)
                value += outlet_[static_cast<std::size_t>(l)] * (ys_(k - l) - side * jump(k - l, n_));
            for (long l = 0; l <= d1_; ++l) value += input_[static_cast<std::size_t>(l)] * us_(k - l);
            return value;
        }
        // The mean of the law over the hold [t_k, t_{k+1}]: its values at t_k^- and t_{k+1}^-, the
        // latter on the estimate one step ahead with zero innovation.
        std::vector<double> ahead = uh_, ahead_source = source_;
        level(k + 1, 0.0, true, ahead, ahead_source);
        return 0.5 * (hold_law(k, uh_, y) + hold_law(k + 1, ahead, ahead[n_]));
    }

private:
    /// The jump at x_i at t_m, U_{m-i-d1} - U_{m-i-d1-1}; x_N's is the outlet's.
    double jump(long m, std::size_t i) const {
        const long inlet_step = m - static_cast<long>(i) - d1_;
        return us_(inlet_step) - us_(inlet_step - 1);
    }

    /// Advances (uh, source) from level m - 1 to level m by fixed-point iteration.
    void level(long m, double y, bool zero_innovation, std::vector<double>& uh, std::vector<double>& source) const {
        const double delayed = ys_(m - d2_) - 0.5 * jump(m - d2_, n_);
        std::vector<double> next = uh, next_source(n_ + 1, 0.0);
        next[0] = us_(m - d1_);
        auto source_at = [&](std::size_t i) {
            double integral =
                0.0;  // each cell with the sides facing it: uh_j - J_j right of x_j, uh_{j+1} left of x_{j+1}
            const double* row = f_.data() + i * (n_ + 1);
            for (std::size_t j = i; j < n_; ++j)
                integral += 0.5 * (row[j] * (next[j] - jump(m, j)) + row[j + 1] * next[j + 1]);
            const double innovation = zero_innovation ? 0.0 : y - next[n_];
            return c_[i] * delayed + t_ * integral + p_[i] * innovation;
        };
        for (int iteration = 0; iteration < 200; ++iteration) {
            for (std::size_t i = 0; i <= n_; ++i) next_source[i] = source_at(i);
            double change = 0.0;
            for (std::size_t i = 1; i <= n_; ++i) {
                const double value = uh[i - 1] + 0.5 * t_ * (source[i - 1] + next_source[i]);
                change = std::max(change, std::abs(value - next[i]));
                next[i] = value;
            }
            if (change <= 1e-15 * (1.0 + std::abs(next[n_]))) break;
        }
        for (std::size_t i = 0; i <= n_; ++i) next_source[i] = source_at(i);
        uh = next;
        source = next_source;
    }

    /// The law at t_m^- on the one-sided values of the held input: x = 0+ the older side,
    /// inner nodes their means, x = 1- the newer; u(1, t_m^-) the older side, u(1, t_{m-d2}^+)
    /// the newer (or the mean, law_on_means); U(t_m^-) = U_{m-1}, U(t_{m-d1}^+) = U_{m-d1}. y_m = outlet_now.
    double hold_law(long m, const std::vector<double>& uh, double outlet_now) const {
        double value = spatial_[0] * (uh[0] - jump(m, 0)) + spatial_[n_] * uh[n_];
        for (std::size_t i = 1; i < n_; ++i) value += spatial_[i] * (uh[i] - 0.5 * jump(m, i));
        auto y = [&](long step) { return step == m ? outlet_now : ys_(step); };
        for (long l = 0; l <= d2_; ++l) {
            const double side = l == 0 ? 1.0 : (l == d2_ && !coordinates_.law_on_means ? 0.0 : 0.5);
            value += outlet_[static_cast<std::size_t>(l)] * (y(m - l) - side * jump(m - l, n_));
        }
        for (long l = 0; l <= d1_; ++l) {
            const double held = l == 0 ? us_(m - 1) : (l == d1_ ? us_(m - l) : 0.5 * (us_(m - l) + us_(m - l - 1)));
            value += input_[static_cast<std::size_t>(l)] * held;
        }
        return value;
    }

    std::size_t n_;
    long d1_ = 0, d2_ = 0;
    double t_;
    OutletLawSampling law_;
    Coordinates coordinates_;
    std::vector<double> c_, p_, f_, spatial_, outlet_, input_, uh_, source_;
    History ys_, us_;
};

/// sum_l k_y[l] y_{k-l} + sum_l k_u[l] U_{k-l} (zero before step 0).
double fir_value(const OutletFir& fir, const std::vector<double>& y, const std::vector<double>& u, std::size_t k) {
    double value = 0.0;
    for (std::size_t l = 0; l < fir.k_y.size() && l <= k; ++l) value += fir.k_y[l] * y[k - l];
    for (std::size_t l = 0; l < fir.k_u.size() && l <= k; ++l) value += fir.k_u[l] * u[k - l];
    return value;
}

double abs_sum(const std::vector<double>& values) {
    double sum = 0.0;
    for (double v : values) sum += std::abs(v);
    return sum;
}

struct Setup {
    pide::solver::Plant plant;
    KernelSolution solution;
    ObserverGain gain;
};

Setup setup(double d1, double d2, std::size_t observer_grid) {
    pide::solver::Plant plant = solver_test::paper_plant(d1, d2);
    KernelSolution solution = pide::solver::solve(plant, 160);
    ObserverGain gain = pide::solver::solve_observer_gain(plant, 4 * observer_grid);
    return {plant, solution, gain};
}

void compare_with_explicit(double d1, double d2, pide::Quadrature rule, OutletLawSampling law, double tail_tolerance,
                           Coordinates coordinates = {}) {
    constexpr std::size_t kGrid = 50;
    const Setup s = setup(d1, d2, kGrid);
    FirOptions options;
    options.tail_tolerance = tail_tolerance;
    options.observer.law = law;
    options.observer.outlet = coordinates.outlet;
    options.observer.law_on_outlet_means = coordinates.law_on_means;
    const OutletFir fir = pide::solver::outlet_fir(s.solution, s.gain, 1.0 / kGrid, rule, options);
    REQUIRE(fir.observer_grid == kGrid);
    ExplicitObserverLaw reference(s.plant, s.solution, s.gain, kGrid, rule, law, coordinates);

    std::mt19937_64 engine(7);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    const std::size_t steps = 2 * (fir.k_y.size() + fir.k_u.size());
    std::vector<double> y(steps), u(steps);
    for (std::size_t k = 0; k < steps; ++k) {
        y[k] = uniform(engine);
        u[k] = uniform(engine);
    }
    const std::size_t start_up = std::max(fir.k_y.size(), fir.k_u.size());
    // |dropped taps| times max |input| = 1, plus rounding.
    const double bound =
        fir.y_window.dropped_tail * abs_sum(fir.k_y) + fir.u_window.dropped_tail * abs_sum(fir.k_u) + 1e-12;
    double largest = 0.0, difference = 0.0, start_difference = 0.0;
    for (std::size_t k = 0; k < steps; ++k) {
        const double expected = reference.advance(y[k], u[k]);
        const double error = std::abs(fir_value(fir, y, u, k) - expected);
        largest = std::max(largest, std::abs(expected));
        if (k >= start_up)
            difference = std::max(difference, error);
        else
            start_difference = std::max(start_difference, error);
    }
    MESSAGE("D1 = " << d1 << ", D2 = " << d2 << ", rule " << static_cast<int>(rule) << ", law " << static_cast<int>(law)
                    << ", tail tolerance " << tail_tolerance << ": windows " << fir.y_window.window_s << " s ("
                    << fir.k_y.size() << " taps), " << fir.u_window.window_s << " s (" << fir.k_u.size()
                    << "), dropped " << fir.y_window.dropped_tail << ", " << fir.u_window.dropped_tail << "; max |R| "
                    << largest << ", max |R_fir - R| " << difference << " after the start-up (bound " << bound << "), "
                    << start_difference << " before");
    CHECK(largest > 0.5);
    CHECK(difference <= bound);
    CHECK(start_difference <= bound);
}

}  // namespace

TEST_CASE("outlet FIR: equals the explicit observer and law for random outlet and input sequences") {
    for (OutletLawSampling law : {OutletLawSampling::hold, OutletLawSampling::firmware}) {
        compare_with_explicit(1.0, 2.0, pide::Quadrature::trapezoid, law, 0.0);
        compare_with_explicit(2.0, 1.0, pide::Quadrature::trapezoid, law, 0.0);
        compare_with_explicit(1.0, 2.0, pide::Quadrature::simpson_alt, law, 0.0);
        compare_with_explicit(1.0, 2.0, pide::Quadrature::trapezoid, law, 1e-8);
        compare_with_explicit(2.0, 1.0, pide::Quadrature::simpson_alt, law, 1e-8);
        // The raw outlet sample y and the law on its newer side.
        compare_with_explicit(1.0, 2.0, pide::Quadrature::trapezoid, law, 0.0, {OutletCoordinates::raw, false});
        compare_with_explicit(2.0, 1.0, pide::Quadrature::simpson_alt, law, 1e-8, {OutletCoordinates::raw, false});
    }
}

TEST_CASE("outlet FIR: default windows are the bulk, 1 + D2 and 2 + D1 (+ T), tails as reported") {
    constexpr std::size_t kGrid = 100;
    for (const auto& [d1, d2] : {std::pair{1.0, 2.0}, std::pair{2.0, 1.0}}) {
        const Setup s = setup(d1, d2, kGrid);
        const OutletFir fir = pide::solver::outlet_fir(s.solution, s.gain, 1.0 / kGrid, pide::Quadrature::trapezoid);
        MESSAGE("D1 = " << d1 << ", D2 = " << d2 << ", T = 0.01: k_y " << fir.k_y.size() << " taps ("
                        << fir.y_window.window_s << " s, dropped " << fir.y_window.dropped_tail << "), k_u "
                        << fir.k_u.size() << " taps (" << fir.u_window.window_s << " s, dropped "
                        << fir.u_window.dropped_tail << "), implicit gain " << fir.implicit_gain);
        // The continuous observer forgets a source one time unit after it acts: z acts at lags 0
        // and D2, U at D1 (inlet) and, through the outlet's jump in the injection's
        // y_k = z_k + (U_{k-N-d1} - U_{k-N-d1-1})/2, until 2 + D1 + T.
        const auto lags = [](double seconds) { return static_cast<std::size_t>(std::lround(seconds * kGrid)); };
        CHECK(fir.outlet_jump_lag == lags(1.0 + d1));
        CHECK(fir.k_y.size() == lags(1.0 + d2) + 1);
        CHECK(fir.k_u.size() == lags(2.0 + d1) + 2);
        CHECK(fir.y_window.bulk == fir.k_y.size());
        CHECK(fir.u_window.bulk == fir.k_u.size());
        CHECK(fir.y_window.window_s == doctest::Approx(1.0 + d2));
        CHECK(fir.u_window.window_s == doctest::Approx(2.0 + d1 + 1.0 / kGrid));
        CHECK(fir.y_window.dropped_tail <= 1e-4);
        CHECK(fir.u_window.dropped_tail <= 1e-4);
        const pide::solver::FirLengthBounds bounds = pide::solver::outlet_fir_length_bounds(1.0 / kGrid, d1, d2);
        CHECK(bounds.y_min == fir.k_y.size());
        CHECK(bounds.u_min == fir.k_u.size());
        CHECK(bounds.y_max == bounds.y_min + lags(FirOptions{}.horizon_extra_s));
        CHECK(bounds.u_max == bounds.u_min + lags(FirOptions{}.horizon_extra_s));
        // A tight tolerance keeps more, never less than the bulk, and at most the horizon.
        FirOptions tight;
        tight.tail_tolerance = 1e-8;
        const OutletFir longer =
            pide::solver::outlet_fir(s.solution, s.gain, 1.0 / kGrid, pide::Quadrature::trapezoid, tight);
        CHECK(longer.k_y.size() > fir.k_y.size());
        CHECK(longer.k_y.size() <= bounds.y_max);
        CHECK(longer.k_u.size() >= fir.k_u.size());
        CHECK(longer.k_u.size() <= bounds.u_max);
        CHECK(longer.y_window.dropped_tail <= 1e-8);
        CHECK(longer.u_window.dropped_tail <= 1e-8);
        // Dropped: the tail beyond the cut, recomputed from the uncut response.
        FirOptions uncut;
        uncut.tail_tolerance = 0.0;
        const OutletFir full =
            pide::solver::outlet_fir(s.solution, s.gain, 1.0 / kGrid, pide::Quadrature::trapezoid, uncut);
        REQUIRE(full.k_y.size() >= fir.k_y.size());
        double dropped = 0.0;
        for (std::size_t l = fir.k_y.size(); l < full.k_y.size(); ++l) dropped += std::abs(full.k_y[l]);
        CHECK(dropped / abs_sum(fir.k_y) == doctest::Approx(fir.y_window.dropped_tail).epsilon(1e-9));
        // Past 1 + D the response is the observer's discretisation residual.
        const std::size_t bulk = static_cast<std::size_t>(std::lround((1.0 + d2) * kGrid)) + 1;
        double tail_peak = 0.0;
        for (std::size_t l = bulk + 1; l < full.k_y.size(); ++l) tail_peak = std::max(tail_peak, std::abs(full.k_y[l]));
        MESSAGE("max |k_y| past 1 + D2: " << tail_peak << " of peak " << full.y_window.peak);
        CHECK(tail_peak <= 1e-3 * full.y_window.peak);
        // k_u[0]: the hold law's weight of U_k, half of its weight at t_{k+1}^- (trapezoid:
        // T J(0,0)/2 at lag 0 and T J(T/D1, 0) at lag 1, on the mean of U_k and U_{k-1}).
        const double t = 1.0 / kGrid;
        CHECK(fir.k_u[0] ==
              doctest::Approx(0.5 * (0.5 * t * s.solution.j0(0.0) + 0.5 * t * s.solution.j0(t / d1))).epsilon(1e-12));
        FirOptions firmware;
        firmware.observer.law = OutletLawSampling::firmware;
        const OutletFir at_samples =
            pide::solver::outlet_fir(s.solution, s.gain, t, pide::Quadrature::trapezoid, firmware);
        CHECK(at_samples.k_u[0] == doctest::Approx(0.5 * t * s.solution.j0(0.0)).epsilon(1e-12));
    }
}

TEST_CASE("outlet FIR: the library observer's advance() matches the explicit observer step by step") {
    constexpr std::size_t kGrid = 40;
    const Setup s = setup(2.0, 1.0, kGrid);
    for (OutletLawSampling law : {OutletLawSampling::hold, OutletLawSampling::firmware}) {
        pide::solver::ObserverOptions options;
        options.law = law;
        pide::solver::OutletObserver observer(s.solution, s.gain, 1.0 / kGrid, pide::Quadrature::simpson_alt, options);
        ExplicitObserverLaw reference(s.plant, s.solution, s.gain, kGrid, pide::Quadrature::simpson_alt, law);
        std::mt19937_64 engine(11);
        std::uniform_real_distribution<double> uniform(-1.0, 1.0);
        double difference = 0.0;
        for (int k = 0; k < 400; ++k) {
            const double y = uniform(engine), u = uniform(engine);
            difference = std::max(difference, std::abs(observer.advance(y, u) - reference.advance(y, u)));
        }
        CHECK(difference <= 1e-12);
    }
}

TEST_CASE("outlet FIR: refused grids and delays") {
    const Setup s = setup(1.0, 2.0, 50);
    CHECK_THROWS_AS(pide::solver::outlet_fir(s.solution, s.gain, 0.03, pide::Quadrature::trapezoid),
                    std::invalid_argument);
    CHECK_THROWS_AS(pide::solver::outlet_fir(s.solution, s.gain, 0.0, pide::Quadrature::trapezoid),
                    std::invalid_argument);
    const Setup off = setup(1.005, 2.0, 50);
    CHECK_THROWS_AS(pide::solver::outlet_fir(off.solution, off.gain, 0.02, pide::Quadrature::trapezoid),
                    std::invalid_argument);
    const Setup other = setup(2.0, 1.0, 50);
    CHECK_THROWS_AS(pide::solver::outlet_fir(s.solution, other.gain, 0.02, pide::Quadrature::trapezoid),
                    std::invalid_argument);
    FirOptions negative;
    negative.tail_tolerance = -1.0;
    CHECK_THROWS_AS(pide::solver::outlet_fir(s.solution, s.gain, 0.02, pide::Quadrature::trapezoid, negative),
                    std::invalid_argument);
}

// The same observer and law in the outlet coordinates z_k = y_k - (U_{k-N_o} - U_{k-N_o-1})/2,
// N_o = N + d1: with the law on the outlet's newer side it is the (y, U) filter exactly
// (a change of variables); with the law on the means (the default) the two differ by the
// law's oldest outlet term alone, -(o_{d2}/4) (J_out(k-d2) + J_out(k+1-d2)) (the hold law's
// two samplings of the lag-d2 value, each by half the jump).
TEST_CASE("outlet FIR: the jump-corrected filter against the (y, U) filter on the same sequences") {
    constexpr std::size_t kGrid = 50;
    for (const auto& [d1, d2] : {std::pair{1.0, 2.0}, std::pair{2.0, 1.0}}) {
        const Setup s = setup(d1, d2, kGrid);
        const double t = 1.0 / kGrid;
        FirOptions raw;
        raw.tail_tolerance = 0.0;
        raw.observer.outlet = OutletCoordinates::raw;
        raw.observer.law_on_outlet_means = false;
        FirOptions exact = raw;
        exact.observer.outlet = OutletCoordinates::jump_corrected;
        FirOptions means = exact;
        means.observer.law_on_outlet_means = true;
        const OutletFir by_y = pide::solver::outlet_fir(s.solution, s.gain, t, pide::Quadrature::simpson_alt, raw);
        const OutletFir by_z_exact =
            pide::solver::outlet_fir(s.solution, s.gain, t, pide::Quadrature::simpson_alt, exact);
        const OutletFir by_z = pide::solver::outlet_fir(s.solution, s.gain, t, pide::Quadrature::simpson_alt, means);
        REQUIRE(by_y.outlet_jump_lag == 0);
        const std::size_t m = by_z.outlet_jump_lag;
        REQUIRE(m == static_cast<std::size_t>(std::lround((1.0 + d1) * kGrid)));
        const pide::solver::OutletObserver observer(s.solution, s.gain, t, pide::Quadrature::simpson_alt);
        const double oldest_outlet_weight = observer.law().outlet.back();
        const auto d2_steps = static_cast<long>(std::lround(d2 * kGrid));

        std::mt19937_64 engine(5);
        std::uniform_real_distribution<double> uniform(-1.0, 1.0);
        const std::size_t steps = 2 * (by_y.k_y.size() + by_y.k_u.size());
        std::vector<double> y(steps), u(steps), z(steps);
        auto at = [](const std::vector<double>& v, long k) { return k >= 0 ? v[static_cast<std::size_t>(k)] : 0.0; };
        auto outlet_jump = [&](long k) {
            return at(u, k - static_cast<long>(m)) - at(u, k - static_cast<long>(m) - 1);
        };
        for (std::size_t k = 0; k < steps; ++k) {
            y[k] = uniform(engine);
            u[k] = uniform(engine);
            z[k] = y[k] - 0.5 * outlet_jump(static_cast<long>(k));
            // The filter's own z of the sample, from U_{k-l} at input[l].
            std::vector<double> input(m + 2, 0.0);
            for (std::size_t l = 1; l < input.size(); ++l)
                input[l] = at(u, static_cast<long>(k) - static_cast<long>(l));
            CHECK(by_z.outlet_coordinate(y[k], input.data()) == z[k]);
        }
        double exact_difference = 0.0, means_difference = 0.0, largest = 0.0, largest_term = 0.0;
        for (std::size_t k = 0; k < steps; ++k) {
            const auto kk = static_cast<long>(k);
            const double reference = fir_value(by_y, y, u, k);
            largest = std::max(largest, std::abs(reference));
            exact_difference = std::max(exact_difference, std::abs(fir_value(by_z_exact, z, u, k) - reference));
            const double oldest_term =
                -0.25 * oldest_outlet_weight * (outlet_jump(kk - d2_steps) + outlet_jump(kk + 1 - d2_steps));
            largest_term = std::max(largest_term, std::abs(oldest_term));
            means_difference = std::max(means_difference, std::abs(fir_value(by_z, z, u, k) - reference - oldest_term));
        }
        MESSAGE("D1 = " << d1 << ", D2 = " << d2 << ", T = " << t << ": k_u " << by_y.k_u.size() << " taps on (y, U), "
                        << by_z_exact.k_u.size() << " on (z, U) with the law on the newer side; max |R| " << largest
                        << ", max |R_z - R_y| " << exact_difference << "; with the means: the oldest term up to "
                        << largest_term << ", max |R_z - R_y - term| " << means_difference);
        CHECK(largest > 0.5);
        CHECK(largest_term > 1e-3);
        CHECK(exact_difference <= 1e-12 * largest);
        CHECK(means_difference <= 1e-12 * largest);
    }
}
