// An independent evaluation of the discrete control law in long double, for
// the tests: full sample records instead of rings, quadrature weights written
// out per rule, end-interval weights by moment matching (a Vandermonde solve),
// history interpolation by Neville's scheme, the reconstruction evaluated node
// by node, and the implicit lag-0 input term solved by linearity. The
// header's source-term correction tables (already law coefficients on the
// sensor rows and the outlet history) are applied as given. With
// hold_midpoint every sample is stored as the mean of the two sides of the held
// input's jump on it, u - (U_{k-N-jq} - U_{k-N-jq-1})/2 from the record of
// applied inputs (N = D1/T, q = dy/T), and the law adds the header's jump correction
// times the half jumps of the outlet samples at lags D2/T + m; its input term integrates the held
// staircase over the hold cells at t_k + T/2 (hold_cell_integral).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "pide/gains_format.hpp"

namespace reference {

using Real = long double;

struct Config {
    std::vector<Real> j1, g1, j0;
    std::vector<Real> spatial_correction;  ///< [lag][sensor < M-1], empty: none
    std::vector<Real> outlet_correction;   ///< [lag], empty: none
    std::vector<Real> jump_correction;     ///< [m]: weights of the half jumps of outlet lags D2/T + m
    Real period_s = 0, input_delay_s = 0, state_delay_s = 0;
    std::size_t sensor_count = 0, reconstruction_factor = 1;
    pide::Quadrature rule = pide::Quadrature::simpson_alt;
    Real filter_tau_s = 0;
    bool saturation = false;
    Real lo = 0, hi = 0;
    std::uint32_t max_bad_outlet = 5;
    Real safe_output = 0;
    bool hold_midpoint = false;
};

/// Composite weights over n intervals, in units of h.
inline std::vector<Real> rule_weights(pide::Quadrature rule, std::size_t n) {
    std::vector<Real> w(n + 1, 0.0L);
    if (n == 0) return w;
    auto simpson_on = [&w](std::size_t first, std::size_t intervals) {
        for (std::size_t p = 0; p < intervals; p += 2) {
            w[first + p] += 1.0L / 3;
            w[first + p + 1] += 4.0L / 3;
            w[first + p + 2] += 1.0L / 3;
        }
    };
    const bool alt = rule == pide::Quadrature::simpson_alt && n >= 8;
    if (rule == pide::Quadrature::trapezoid || n == 1) {
        for (std::size_t i = 0; i < n; ++i) {
            w[i] += 0.5L;
            w[i + 1] += 0.5L;
        }
    } else if (alt) {
        const Real ends[4] = {17, 59, 43, 49};
        for (std::size_t i = 0; i <= n; ++i) w[i] = 1.0L;
        for (std::size_t i = 0; i < 4; ++i) w[i] = w[n - i] = ends[i] / 48;
    } else if (n % 2 == 0) {
        simpson_on(0, n);
    } else {
        simpson_on(0, n - 3);
        const Real three_eighths[4] = {3, 9, 9, 3};
        for (std::size_t i = 0; i < 4; ++i) w[n - 3 + i] += three_eighths[i] / 8;
    }
    return w;
}

/// Weights of f(nodes[i]) that integrate every polynomial of degree < nodes.size() over [a, b].
inline std::vector<Real> moment_weights(const std::vector<Real>& nodes, Real a, Real b) {
    const std::size_t n = nodes.size();
    std::vector<std::vector<Real>> m(n, std::vector<Real>(n + 1));
    for (std::size_t p = 0; p < n; ++p) {
        for (std::size_t i = 0; i < n; ++i) m[p][i] = std::pow(nodes[i], static_cast<Real>(p));
        m[p][n] = (std::pow(b, static_cast<Real>(p + 1)) - std::pow(a, static_cast<Real>(p + 1))) / (p + 1);
    }
    for (std::size_t c = 0; c < n; ++c) {
        std::size_t pivot = c;
        for (std::size_t r = c + 1; r < n; ++r)
            if (std::fabs(m[r][c]) > std::fabs(m[pivot][c])) pivot = r;
        std::swap(m[c], m[pivot]);
        for (std::size_t r = 0; r < n; ++r) {
            if (r == c) continue;
            const Real f = m[r][c] / m[c][c];
            for (std::size_t k = c; k <= n; ++k) m[r][k] -= f * m[c][k];
        }
    }
    std::vector<Real> w(n);
    for (std::size_t i = 0; i < n; ++i) w[i] = m[i][n] / m[i][i];
    return w;
}

/// Neville: value at x of the polynomial through (xs[i], ys[i]).
inline Real neville(std::vector<Real> xs, std::vector<Real> ys, Real x) {
    for (std::size_t level = 1; level < xs.size(); ++level)
        for (std::size_t i = 0; i + level < xs.size(); ++i)
            ys[i] = ((x - xs[i + level]) * ys[i] + (xs[i] - x) * ys[i + 1]) / (xs[i] - xs[i + level]);
    return ys[0];
}

/// \int_0^D k(lag) h(lag) dlag from k at the delay-grid nodes and h(l) = history at lag l T.
inline Real delay_integral(pide::Quadrature rule, Real delay, Real period, const std::vector<Real>& k,
                           const std::function<Real(std::size_t)>& history, Real* abs_sum) {
    const Real ratio = delay / period;
    std::size_t n = static_cast<std::size_t>(std::floor(ratio + 1e-9L * (1 + ratio)));
    Real e = ratio - static_cast<Real>(n);
    if (e < 1e-9L * (1 + ratio)) e = 0;
    std::vector<Real> w = rule_weights(rule, n);
    std::vector<Real> h(n + 1);
    for (std::size_t m = 0; m <= n; ++m) h[m] = history(m);
    if (e > 0) {
        const std::size_t degree = rule == pide::Quadrature::trapezoid ? 1 : 3;
        const std::size_t first = n >= degree - 1 ? n - (degree - 1) : 0;
        std::vector<Real> nodes;
        for (std::size_t m = first; m <= n; ++m) nodes.push_back(static_cast<Real>(m));
        nodes.push_back(static_cast<Real>(n) + e);
        const std::vector<Real> we = moment_weights(nodes, static_cast<Real>(n), static_cast<Real>(n) + e);
        w.push_back(0);
        for (std::size_t i = 0; i < nodes.size(); ++i) w[first + i] += we[i];
        std::vector<Real> xs, ys;
        const std::size_t lo = degree == 1 ? n : (n >= 1 ? n - 1 : 0);
        for (std::size_t l = lo; l < lo + degree + 1; ++l) {
            xs.push_back(static_cast<Real>(l));
            ys.push_back(history(l));
        }
        h.push_back(neville(xs, ys, static_cast<Real>(n) + e));
    }
    Real sum = 0;
    for (std::size_t m = 0; m < w.size(); ++m) {
        sum += period * w[m] * k[m] * h[m];
        if (abs_sum) *abs_sum += std::fabs(period * w[m] * k[m] * h[m]);
    }
    return sum;
}

/// hold_midpoint's input integral at t_k + T/2: history(l) = U_{k-l} is held over lags
/// [l - 1/2, l + 1/2] T (cut to [0, 1/2] at l = 0 and to [n - 1/2, n] at l = n = D1/T), and k
/// over each cell is the quadratic through the three nearest nodes (the line through both
/// when n = 1), integrated exactly by moment weights.
inline Real hold_cell_integral(Real delay, Real period, const std::vector<Real>& k,
                               const std::function<Real(std::size_t)>& history, Real* abs_sum) {
    const auto n = static_cast<std::size_t>(std::lround(delay / period));
    Real sum = 0;
    for (std::size_t l = 0; l <= n; ++l) {
        const Real a = l == 0 ? 0 : static_cast<Real>(l) - 0.5L;
        const Real b = l == n ? static_cast<Real>(n) : static_cast<Real>(l) + 0.5L;
        const std::size_t first = n == 1 ? 0 : l == 0 ? 0 : l == n ? n - 2 : l - 1;
        const std::size_t count = n == 1 ? 2 : 3;
        std::vector<Real> nodes;
        for (std::size_t m = first; m < first + count; ++m) nodes.push_back(static_cast<Real>(m));
        const std::vector<Real> w = moment_weights(nodes, a, b);
        Real cell = 0;
        for (std::size_t i = 0; i < count; ++i) cell += w[i] * k[first + i];
        const Real term = period * cell * history(l);
        sum += term;
        if (abs_sum) *abs_sum += std::fabs(term);
    }
    return sum;
}

class Law {
public:
    explicit Law(Config c) : c_(std::move(c)) {}

    std::function<Real(std::size_t)> input_preload = [](std::size_t) { return 0.0L; };
    std::function<Real(std::size_t)> outlet_preload = [](std::size_t) { return 0.0L; };

    /// One step; scale receives the sum of |terms| (the size of the numbers combined).
    Real step(const std::vector<Real>& raw, Real* scale = nullptr) {
        const std::size_t M = c_.sensor_count;
        const long k = static_cast<long>(outlet_.size());
        std::vector<Real> row(M - 1);
        for (std::size_t j = 0; j + 1 < M; ++j)
            row[j] = std::isfinite(raw[j]) ? raw[j] - half_jump(k, j) : (k == 0 ? 0.0L : sensors_.back()[j]);
        sensors_.push_back(row);
        const bool outlet_good = std::isfinite(raw[M - 1]);
        if (k == 0) last_outlet_ = outlet_preload(1);
        if (outlet_good) last_outlet_ = raw[M - 1];
        outlet_.push_back(c_.hold_midpoint ? last_outlet_ - half_jump(k, M - 1)
                                           : (outlet_good ? raw[M - 1] : outlet(k - 1)));
        bad_outlet_run_ = outlet_good ? 0 : bad_outlet_run_ + 1;

        Real abs_sum = 0;
        Real known = spatial(k, &abs_sum) + correction(k, &abs_sum);
        if (c_.hold_midpoint) {
            const long last = static_cast<long>(std::lround(c_.state_delay_s / c_.period_s));
            for (std::size_t m = 0; m < c_.jump_correction.size(); ++m) {
                const Real end = c_.jump_correction[m] * half_jump(k - last - static_cast<long>(m), M - 1);
                known += end;
                abs_sum += std::fabs(end);
            }
        }
        known += delay_integral(
            c_.rule, c_.state_delay_s, c_.period_s, scaled(c_.g1, 1 / c_.state_delay_s),
            [&](std::size_t l) { return outlet(k - static_cast<long>(l)); }, &abs_sum);
        auto input_integral = [&](Real u_now, Real* sum) {
            const auto history = [&](std::size_t l) { return l == 0 ? u_now : applied(k - static_cast<long>(l)); };
            return c_.hold_midpoint ? hold_cell_integral(c_.input_delay_s, c_.period_s, c_.j0, history, sum)
                                    : delay_integral(c_.rule, c_.input_delay_s, c_.period_s, c_.j0, history, sum);
        };
        const Real i0 = input_integral(0, &abs_sum);
        const Real c0 = input_integral(1, nullptr) - i0;
        const Real command = (known + i0) / (1 - c0);
        abs_sum += std::fabs(command);
        if (scale) *scale = abs_sum;

        const Real previous = applied(k - 1);
        const Real a = c_.period_s / (c_.filter_tau_s + c_.period_s);
        Real u = previous + a * (command - previous);
        if (c_.saturation) u = std::min(std::max(u, c_.lo), c_.hi);
        if (!std::isfinite(u) || bad_outlet_run_ >= c_.max_bad_outlet) u = c_.safe_output;
        applied_.push_back(u);
        return u;
    }

private:
    /// (U_{s-L} - U_{s-L-1})/2 with L = D1/T + j dy/T: the held input's jump on sensor j at step s.
    Real half_jump(long s, std::size_t j) const {
        if (!c_.hold_midpoint) return 0;
        const Real dy = 1.0L / static_cast<Real>(c_.sensor_count - 1);
        const long lag = std::lround(c_.input_delay_s / c_.period_s + static_cast<Real>(j) * dy / c_.period_s);
        return (applied(s - lag) - applied(s - lag - 1)) / 2;
    }
    static std::vector<Real> scaled(std::vector<Real> v, Real s) {
        for (Real& x : v) x *= s;
        return v;
    }
    Real sensor(std::size_t j, long k) const { return sensors_[static_cast<std::size_t>(k < 0 ? 0 : k)][j]; }
    Real outlet(long k) const {
        return k >= 0 ? outlet_[static_cast<std::size_t>(k)]
                      : outlet_preload(static_cast<std::size_t>(-k)) - half_jump(k, c_.sensor_count - 1);
    }
    Real applied(long k) const {
        return k >= 0 ? applied_[static_cast<std::size_t>(k)] : input_preload(static_cast<std::size_t>(-k));
    }
    Real spatial(long k, Real* abs_sum) const {
        const std::size_t M = c_.sensor_count, R = c_.reconstruction_factor;
        const std::size_t intervals = (M - 1) * R;
        const std::vector<Real> w = rule_weights(c_.rule, intervals);
        const Real h = 1.0L / static_cast<Real>(intervals);
        const Real dy = 1.0L / static_cast<Real>(M - 1);
        Real sum = 0;
        for (std::size_t i = 0; i <= intervals; ++i) {
            Real value;
            if (i == intervals) {
                value = outlet(k);
            } else {
                const std::size_t j = i / R, m = i % R;
                const Real lag = static_cast<Real>(m) * dy / (static_cast<Real>(R) * c_.period_s);
                long whole = static_cast<long>(std::floor(lag + 1e-9L));
                Real frac = lag - static_cast<Real>(whole);
                if (frac < 1e-9L) frac = 0;
                value = (1 - frac) * sensor(j, k - whole);
                if (frac > 0) value += frac * sensor(j, k - whole - 1);
            }
            sum += h * w[i] * c_.j1[i] * value;
            *abs_sum += std::fabs(h * w[i] * c_.j1[i] * value);
        }
        return sum;
    }

    Real correction(long k, Real* abs_sum) const {
        const std::size_t width = c_.sensor_count - 1;
        Real sum = 0;
        for (std::size_t i = 0; i < c_.spatial_correction.size(); ++i) {
            const Real term = c_.spatial_correction[i] * sensor(i % width, k - static_cast<long>(i / width));
            sum += term;
            *abs_sum += std::fabs(term);
        }
        for (std::size_t l = 0; l < c_.outlet_correction.size(); ++l) {
            const Real term = c_.outlet_correction[l] * outlet(k - static_cast<long>(l));
            sum += term;
            *abs_sum += std::fabs(term);
        }
        return sum;
    }

    Config c_;
    std::vector<std::vector<Real>> sensors_;
    std::vector<Real> outlet_, applied_;
    std::uint32_t bad_outlet_run_ = 0;
    Real last_outlet_ = 0;  ///< the last good outlet sample (raw)
};

}  // namespace reference
