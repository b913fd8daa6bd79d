#include "pide/solver/outlet_fir.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "whole_steps.hpp"

namespace pide::solver {
namespace {

constexpr double kRestLevel = 1e-17;  // estimate this far below its peak: the rest of the response is rounding

struct Response {
    std::vector<double> values;
};

/// R_l for l = 0..horizon-1 after a unit impulse on the outlet (outlet_impulse) or the input.
Response impulse_response(OutletObserver& observer, bool outlet_impulse, std::size_t horizon, std::size_t min_lags) {
    observer.reset();
    Response response;
    response.values.reserve(horizon);
    double peak_state = 0.0;
    for (std::size_t l = 0; l < horizon; ++l) {
        const double pulse = l == 0 ? 1.0 : 0.0;
        response.values.push_back(outlet_impulse ? observer.advance(pulse, 0.0) : observer.advance(0.0, pulse));
        double state = 0.0;
        for (double v : observer.estimate()) state = std::max(state, std::abs(v));
        peak_state = std::max(peak_state, state);
        if (l + 1 >= min_lags && peak_state > 0.0 && state <= kRestLevel * peak_state) break;
    }
    return response;
}

FirWindow cut(const std::vector<double>& values, std::size_t min_length, double tolerance, double period_s,
              std::vector<double>& kept) {
    const std::size_t count = values.size();
    std::vector<double> suffix(count + 1, 0.0);  // suffix[l] = sum_{m >= l} |k_m|
    for (std::size_t l = count; l-- > 0;) suffix[l] = suffix[l + 1] + std::abs(values[l]);
    std::size_t length = std::min(std::max<std::size_t>(min_length, 1), count);
    while (length < count && suffix[length] > tolerance * (suffix[0] - suffix[length])) ++length;
    FirWindow window;
    window.bulk = min_length;
    window.length = length;
    window.window_s = static_cast<double>(length - 1) * period_s;
    const double kept_sum = suffix[0] - suffix[length];
    window.dropped_tail = kept_sum > 0.0 ? suffix[length] / kept_sum : 0.0;
    window.computed = count;
    for (double v : values) window.peak = std::max(window.peak, std::abs(v));
    kept.assign(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(length));
    return window;
}

/// The bulk of each response (the cut never goes shorter) and the computed horizon.
FirLengthBounds bounds_of(std::size_t n, std::size_t d1, std::size_t d2, std::size_t extra, std::size_t y_lags,
                          std::size_t u_lags, const ObserverOptions& observer) {
    FirLengthBounds b;
    // y (or z): the injection (lag 0) and the delayed outlet (lag d2) leave the observer N steps later.
    b.y_min = std::max(n + d2 + 1, y_lags);
    // U: the inlet at lag d1, transported to the outlet by d1 + N; with the held input's jumps
    // tracked, every node of that characteristic is a source (gone N steps later). The
    // outlet's jump J_out (U at lags N + d1, N + d1 + 1 of the outlet sample):
    //   raw y:  the observer's delayed outlet y - J_out/2 at lag d2 (U to N + d1 + d2 + 1,
    //           gone N steps later) and the law's outlet history: lags 0 .. 2N + d1 + d2;
    //   z:      only the injection's y_k = z_k + J_out(k)/2 (gone N steps later), and the
    //           law's newer-side value at lag d2 unless it reads the mean: lags 0 .. 2N + d1 + 1
    //           (0 .. N + d1 + d2 + 1 without the means when that is longer).
    std::size_t u_bulk = n + d1 + 1;
    if (observer.track_input_jumps) {
        if (observer.outlet == OutletCoordinates::raw)
            u_bulk = 2 * n + d1 + d2 + 1;
        else
            u_bulk = std::max(2 * n + d1 + 2, observer.law_on_outlet_means ? 0 : n + d1 + d2 + 2);
    }
    b.u_min = std::max(u_bulk, u_lags);
    b.y_max = b.y_min + extra;
    b.u_max = b.u_min + extra;
    return b;
}

std::size_t extra_steps(double horizon_extra_s, double period_s) {
    return static_cast<std::size_t>(std::ceil(horizon_extra_s / period_s - 1e-9));
}

void check_options(const FirOptions& options) {
    if (!(options.tail_tolerance >= 0.0))
        throw std::invalid_argument("pide::solver::outlet_fir: tail_tolerance must be >= 0");
    if (!(options.horizon_extra_s >= 0.0) || !std::isfinite(options.horizon_extra_s))
        throw std::invalid_argument("pide::solver::outlet_fir: horizon_extra_s must be finite and >= 0");
}

}  // namespace

FirLengthBounds outlet_fir_length_bounds(double period_s, double input_delay_s, double state_delay_s,
                                         const FirOptions& options) {
    check_options(options);
    constexpr const char* who = "pide::solver::outlet_fir_length_bounds";
    const std::size_t n = detail::require_whole_steps(1.0, period_s, who, "1");
    const std::size_t d1 = detail::require_whole_steps(input_delay_s, period_s, who, "D1");
    const std::size_t d2 = detail::require_whole_steps(state_delay_s, period_s, who, "D2");
    return bounds_of(n, d1, d2, extra_steps(options.horizon_extra_s, period_s), d2 + 1, d1 + 1, options.observer);
}

double OutletFir::outlet_coordinate(double outlet_sample, const double* input) const {
    if (outlet_jump_lag == 0) return outlet_sample;
    return outlet_sample - 0.5 * (input[outlet_jump_lag] - input[outlet_jump_lag + 1]);
}

double OutletFir::control(const double* outlet, const double* input) const {
    double sum = 0.0;
    for (std::size_t l = 0; l < k_y.size(); ++l) sum += k_y[l] * outlet[l];
    for (std::size_t l = 1; l < k_u.size(); ++l) sum += k_u[l] * input[l];
    return implicit_gain * sum;
}

OutletFir outlet_fir(const KernelSolution& solution, const ObserverGain& gain, double period_s, Quadrature rule,
                     const FirOptions& options) {
    check_options(options);
    OutletObserver observer(solution, gain, period_s, rule, options.observer);
    const std::size_t n = observer.grid();
    const std::size_t d1 = observer.input_delay_steps();
    const std::size_t d2 = observer.state_delay_steps();
    const std::size_t extra = extra_steps(options.horizon_extra_s, period_s);

    OutletFir fir;
    fir.observer_grid = n;
    fir.observer_step = 1.0 / static_cast<double>(n);
    fir.input_delay_steps = d1;
    fir.state_delay_steps = d2;
    fir.observer_rank = observer.rank();

    const FirLengthBounds bounds =
        bounds_of(n, d1, d2, extra, observer.law().outlet.size(), observer.law().input.size(), options.observer);
    const Response y_response = impulse_response(observer, true, bounds.y_max, bounds.y_min);
    const Response u_response = impulse_response(observer, false, bounds.u_max, bounds.u_min);
    fir.y_window = cut(y_response.values, bounds.y_min, options.tail_tolerance, period_s, fir.k_y);
    fir.u_window = cut(u_response.values, bounds.u_min, options.tail_tolerance, period_s, fir.k_u);
    fir.implicit_gain = 1.0 / (1.0 - fir.k_u[0]);
    fir.law = observer.law_sampling();
    fir.outlet_jump_lag =
        observer.outlet_coordinates() == OutletCoordinates::jump_corrected ? observer.outlet_jump_lag() : 0;
    return fir;
}

}  // namespace pide::solver
