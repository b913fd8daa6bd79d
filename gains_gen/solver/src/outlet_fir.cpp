#include "pide/kernels/outlet_fir.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pide::kernels {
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
    window.length = length;
    window.window_s = static_cast<double>(length - 1) * period_s;
    const double kept_sum = suffix[0] - suffix[length];
    window.dropped_tail = kept_sum > 0.0 ? suffix[length] / kept_sum : 0.0;
    window.computed = count;
    for (double v : values) window.peak = std::max(window.peak, std::abs(v));
    kept.assign(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(length));
    return window;
}

}  // namespace

double OutletFir::control(const double* outlet, const double* input) const {
    double sum = 0.0;
    for (std::size_t l = 0; l < k_y.size(); ++l) sum += k_y[l] * outlet[l];
    for (std::size_t l = 1; l < k_u.size(); ++l) sum += k_u[l] * input[l];
    return implicit_gain * sum;
}

OutletFir outlet_fir(const KernelSolution& solution, const ObserverGain& gain, double period_s, Quadrature rule,
                     const FirOptions& options) {
    if (!(options.tail_tolerance >= 0.0))
        throw std::invalid_argument("pide::kernels::outlet_fir: tail_tolerance must be >= 0");
    if (!(options.horizon_extra_s >= 0.0) || !std::isfinite(options.horizon_extra_s))
        throw std::invalid_argument("pide::kernels::outlet_fir: horizon_extra_s must be finite and >= 0");
    OutletObserver observer(solution, gain, period_s, rule, options.observer);
    const std::size_t n = observer.grid();
    const std::size_t d1 = observer.input_delay_steps();
    const std::size_t d2 = observer.state_delay_steps();
    const auto extra = static_cast<std::size_t>(std::ceil(options.horizon_extra_s / period_s - 1e-9));

    OutletFir fir;
    fir.observer_grid = n;
    fir.observer_step = 1.0 / static_cast<double>(n);
    fir.input_delay_steps = d1;
    fir.state_delay_steps = d2;
    fir.observer_rank = observer.rank();

    const std::size_t y_lags = observer.law().outlet.size();
    const std::size_t u_lags = observer.law().input.size();
    const Response y_response = impulse_response(observer, true, n + d2 + 1 + extra, n + d2 + 1);
    // A held input's step reaches the outlet after d1 + N and, through the delayed outlet's
    // mean, the source d2 later.
    const std::size_t u_bulk = n + d1 + 1 + (observer.tracks_input_jumps() ? d2 + n + 1 : 0);
    const Response u_response = impulse_response(observer, false, u_bulk + extra, u_bulk);
    fir.y_window = cut(y_response.values, y_lags, options.tail_tolerance, period_s, fir.k_y);
    fir.u_window = cut(u_response.values, u_lags, options.tail_tolerance, period_s, fir.k_u);
    fir.implicit_gain = 1.0 / (1.0 - fir.k_u[0]);
    fir.law = observer.law_sampling();
    return fir;
}

}  // namespace pide::kernels
