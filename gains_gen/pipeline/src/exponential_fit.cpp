#include "pide/gains/exponential_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace pide::gains {

namespace {

using Real = long double;
using Complex = std::complex<Real>;

/// y -= (2 v.y / vnorm2) v over entries from..rows-1, for each of count targets y: four at a
/// time, their sums side by side in one pass over v (each sum in the order of i, as alone).
template <class T>
void reflect(const T* v, T vnorm2, std::size_t from, std::size_t rows, T* const* targets, std::size_t count) {
    constexpr std::size_t kWidth = 4;
    for (std::size_t t = 0; t < count; t += kWidth) {
        const std::size_t width = std::min(kWidth, count - t);
        T* const* y = targets + t;
        T s[kWidth] = {};
        if (width == kWidth) {
            for (std::size_t i = from; i < rows; ++i) {
                const T vi = v[i];
                for (std::size_t c = 0; c < kWidth; ++c) s[c] += vi * y[c][i];
            }
        } else {
            for (std::size_t c = 0; c < width; ++c)
                for (std::size_t i = from; i < rows; ++i) s[c] += v[i] * y[c][i];
        }
        for (std::size_t c = 0; c < width; ++c) s[c] = 2 * s[c] / vnorm2;
        for (std::size_t i = from; i < rows; ++i) {
            const T vi = v[i];
            for (std::size_t c = 0; c < width; ++c) y[c][i] -= s[c] * vi;
        }
    }
}

/// Least squares min |A x - b| in T (A: rows x cols, column-major: column j at matrix[j * rows]),
/// Householder QR with the columns scaled by their largest entry. Returns false when A is rank
/// deficient to working precision.
template <class T>
bool least_squares(const std::vector<T>& matrix, std::size_t rows, std::size_t cols, const std::vector<T>& rhs,
                   std::vector<T>& x) {
    if (rows < cols) return false;
    // Kept from call to call: a fit tries hundreds of systems of up to 0.5 MB, and fresh memory
    // costs a page fault per 4 KiB.
    thread_local std::vector<T> a, b;
    a.resize(rows * cols);
    b.assign(rhs.begin(), rhs.end());
    auto column = [&](std::size_t j) { return a.data() + j * rows; };
    std::vector<T> scale(cols, T(0));
    for (std::size_t j = 0; j < cols; ++j) {
        const T* mj = matrix.data() + j * rows;
        for (std::size_t i = 0; i < rows; ++i) scale[j] = std::max(scale[j], std::fabs(mj[i]));
        if (scale[j] == T(0)) return false;
        if constexpr (std::is_same_v<T, Real>) {
            for (std::size_t i = 0; i < rows; ++i) column(j)[i] = mj[i] / scale[j];  // the largest exactly 1
        } else {
            const T inverse = 1 / scale[j];
            for (std::size_t i = 0; i < rows; ++i) column(j)[i] = mj[i] * inverse;
        }
    }
    std::vector<T> diagonal(cols);
    std::vector<T*> targets;  // the columns right of k, then b
    for (std::size_t k = 0; k < cols; ++k) {
        T* v = column(k);
        T norm = 0;
        for (std::size_t i = k; i < rows; ++i) norm += v[i] * v[i];
        norm = std::sqrt(norm);
        if (norm < static_cast<T>(1e-15L)) return false;
        const T alpha = v[k] > 0 ? -norm : norm;
        v[k] -= alpha;  // v = column k below the diagonal, v_k = a_kk - alpha
        T vnorm2 = 0;
        for (std::size_t i = k; i < rows; ++i) vnorm2 += v[i] * v[i];
        targets.clear();
        for (std::size_t j = k + 1; j < cols; ++j) targets.push_back(column(j));
        targets.push_back(b.data());
        reflect(v, vnorm2, k, rows, targets.data(), targets.size());
        diagonal[k] = alpha;
    }
    std::vector<T> y(cols, T(0));
    for (std::size_t k = cols; k-- > 0;) {
        T s = b[k];
        for (std::size_t j = k + 1; j < cols; ++j) s -= column(j)[k] * y[j];
        y[k] = s / diagonal[k];
    }
    x.resize(cols);
    for (std::size_t j = 0; j < cols; ++j) x[j] = y[j] / scale[j];
    return true;
}

/// Roots of x^p + q[p-1] x^(p-1) + ... + q[0]: Durand-Kerner until every root's |value| is at
/// the rounding level of its evaluation, 8 p eps sum_k |q_k| |x|^k (further sweeps only move the
/// roots by rounding noise), then Newton.
std::vector<Complex> polynomial_roots(const std::vector<Real>& q) {
    const std::size_t p = q.size();
    auto value = [&](Complex x) {
        Complex v(1.0L, 0.0L);
        for (std::size_t k = p; k-- > 0;) v = v * x + q[k];
        return v;
    };
    auto derivative = [&](Complex x) {
        Complex v(static_cast<Real>(p), 0.0L);
        for (std::size_t k = p; k-- > 1;) v = v * x + static_cast<Real>(k) * q[k];
        return v;
    };
    const Real rounding = 8 * static_cast<Real>(p) * std::numeric_limits<Real>::epsilon();
    auto rounding_level = [&](Real magnitude) {
        Real h = 1;
        for (std::size_t k = p; k-- > 0;) h = h * magnitude + std::fabs(q[k]);
        return rounding * h;
    };
    Real radius = 1;
    for (Real c : q) radius = std::max(radius, 1 + std::fabs(c));
    std::vector<Complex> roots(p);
    for (std::size_t k = 0; k < p; ++k)
        roots[k] = std::polar(0.9L * std::min<Real>(radius, 2.0L),
                              0.4L + 6.283185307179586L * static_cast<Real>(k) / static_cast<Real>(p));
    for (int iteration = 0; iteration < 2000; ++iteration) {
        Real change = 0;
        bool at_rounding_level = true;
        for (std::size_t k = 0; k < p; ++k) {
            Complex d(1.0L, 0.0L);
            for (std::size_t j = 0; j < p; ++j)
                if (j != k) d *= roots[k] - roots[j];
            if (std::abs(d) == 0.0L) d = Complex(1e-30L, 0.0L);
            const Complex v = value(roots[k]);
            at_rounding_level = at_rounding_level && std::abs(v) <= rounding_level(std::abs(roots[k]));
            const Complex step = v / d;
            roots[k] -= step;
            change = std::max(change, std::abs(step) / std::max<Real>(1.0L, std::abs(roots[k])));
        }
        if (change < 1e-18L || at_rounding_level) break;
    }
    for (Complex& r : roots)
        for (int i = 0; i < 3; ++i) {
            const Complex d = derivative(r);
            if (std::abs(d) != 0.0L) r -= value(r) / d;
        }
    return roots;
}

double round_to_scalar(double x, bool scalar_is_double) {
    return scalar_is_double ? x : static_cast<double>(static_cast<float>(x));
}

/// Poles of order p from linear prediction on every d-th sample (empty when it fails).
std::vector<Complex> prediction_poles(const std::vector<double>& v, std::size_t p, std::size_t d) {
    std::vector<Real> u;
    for (std::size_t i = 0; i < v.size(); i += d) u.push_back(v[i]);
    if (u.size() < 2 * p + 1) return {};
    const std::size_t rows = u.size() - p;
    thread_local std::vector<Real> a, b;  // kept from call to call, as in least_squares()
    a.resize(rows * p);
    b.resize(rows);
    std::vector<Real> alpha;
    for (std::size_t i = 0; i < rows; ++i) {
        for (std::size_t k = 0; k < p; ++k) a[k * rows + i] = u[i + k];
        b[i] = u[i + p];
    }
    if (!least_squares<Real>(a, rows, p, b, alpha)) return {};
    std::vector<Real> q(p);
    for (std::size_t k = 0; k < p; ++k) q[k] = -alpha[k];
    std::vector<Complex> roots = polynomial_roots(q);
    for (Complex& r : roots) r = d == 1 ? r : std::pow(r, 1.0L / static_cast<Real>(d));
    return roots;
}

/// Real poles first, then one pole (Im > 0) per conjugate pair (not rounded).
std::vector<FittedPole> classify_poles(const std::vector<Complex>& roots) {
    std::vector<FittedPole> real, pairs;
    std::vector<bool> used(roots.size(), false);
    for (std::size_t k = 0; k < roots.size(); ++k) {
        if (used[k]) continue;
        used[k] = true;
        const Complex r = roots[k];
        if (std::fabs(r.imag()) <= 1e-9L * std::abs(r)) {
            real.push_back({{static_cast<double>(r.real()), 0.0}, {}, true});
            continue;
        }
        // Its conjugate partner: the nearest unused root to conj(r).
        std::size_t best = roots.size();
        for (std::size_t j = k + 1; j < roots.size(); ++j)
            if (!used[j] &&
                (best == roots.size() || std::abs(roots[j] - std::conj(r)) < std::abs(roots[best] - std::conj(r))))
                best = j;
        if (best != roots.size()) used[best] = true;
        const Complex upper = r.imag() > 0 ? r : std::conj(r);
        pairs.push_back({{static_cast<double>(upper.real()), static_cast<double>(upper.imag())}, {}, false});
    }
    real.insert(real.end(), pairs.begin(), pairs.end());
    return real;
}

/// x rounded to the scalar, and the neighbouring scalar on the other side of x.
std::pair<double, double> scalar_bracket(double x, bool scalar_is_double) {
    if (scalar_is_double) return {x, x};
    const float r = static_cast<float>(x);
    const float other = static_cast<double>(r) < x ? std::nextafter(r, HUGE_VALF) : std::nextafter(r, -HUGE_VALF);
    return {static_cast<double>(r), static_cast<double>(other)};
}

/// The poles rounded to the scalar. With bracket, each pole also gets its neighbours across the
/// rounding (a real pole: the other neighbour; a pair: the other neighbour in Re, and in Im), so
/// that the residues can interpolate between them: one rounded pole z alone misses z^m by
/// m |dz| relative, about 3e-5 at m = 1000 in float.
std::vector<FittedPole> rounded_poles(const std::vector<FittedPole>& poles, bool bracket, bool scalar_is_double) {
    std::vector<FittedPole> real, pairs;
    for (const FittedPole& p : poles) {
        const auto re = scalar_bracket(p.z.real(), scalar_is_double);
        if (p.real) {
            real.push_back({{re.first, 0.0}, {}, true});
            if (bracket && re.second != re.first) real.push_back({{re.second, 0.0}, {}, true});
            continue;
        }
        const auto im = scalar_bracket(p.z.imag(), scalar_is_double);
        pairs.push_back({{re.first, im.first}, {}, false});
        if (bracket && re.second != re.first) pairs.push_back({{re.second, im.first}, {}, false});
        if (bracket && im.second != im.first) pairs.push_back({{re.first, im.second}, {}, false});
    }
    real.insert(real.end(), pairs.begin(), pairs.end());
    return real;
}

/// a b as std::complex computes it when the result is a number (without its check for NaN, a
/// library call in long double).
template <class T>
std::complex<T> times(const std::complex<T>& a, const std::complex<T>& b) {
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

double largest_modulus(const std::vector<FittedPole>& poles) {
    double largest = 0.0;
    for (const FittedPole& p : poles) largest = std::max(largest, std::abs(p.z));
    return largest;
}

/// The residue fit's matrix in T on the given taps m (increasing; column-major, a row per tap;
/// cols set): z^m for a real pole, 2 Re z^m and -2 Im z^m (a_re, a_im) for a pair. z^m by
/// repeated multiplication by z, and by z^stride across a gap of stride taps.
template <class T>
void residue_columns(const std::vector<FittedPole>& poles, const std::vector<std::size_t>& taps, std::size_t stride,
                     std::size_t& cols, std::vector<T>& a) {
    cols = 0;
    for (const FittedPole& p : poles) cols += p.real ? 1 : 2;
    const std::size_t rows = taps.size();
    a.resize(rows * cols);
    std::size_t col = 0;
    for (const FittedPole& p : poles) {
        const std::complex<T> z(static_cast<T>(p.z.real()), static_cast<T>(p.z.imag()));
        std::complex<T> step(1, 0);
        for (std::size_t k = 0; k < stride; ++k) step = times(step, z);
        std::complex<T> power(1, 0);
        for (std::size_t row = 0, m = 0; row < rows; ++row) {
            for (; m + stride <= taps[row]; m += stride) power = times(power, step);
            for (; m < taps[row]; ++m) power = times(power, z);
            if (p.real) {
                a[col * rows + row] = power.real();
            } else {
                a[col * rows + row] = 2 * power.real();         // a_re
                a[(col + 1) * rows + row] = -2 * power.imag();  // a_im
            }
        }
        col += p.real ? 1 : 2;
    }
}

/// Residues of the (rounded) poles by least squares in T over all taps (columns from
/// residue_columns()), rounded; false when singular.
template <class T>
bool fit_residues(const std::vector<T>& columns, std::size_t cols, const std::vector<double>& v,
                  std::vector<FittedPole>& poles, bool scalar_is_double) {
    std::vector<T> x;
    if (!least_squares<T>(columns, v.size(), cols, std::vector<T>(v.begin(), v.end()), x)) return false;
    std::size_t col = 0;
    for (FittedPole& p : poles) {
        const double re = round_to_scalar(static_cast<double>(x[col]), scalar_is_double);
        const double im = p.real ? 0.0 : round_to_scalar(static_cast<double>(x[col + 1]), scalar_is_double);
        p.a = {re, im};
        col += p.real ? 1 : 2;
    }
    return true;
}

struct FitQuality {
    double error = 0.0;      ///< max_m |fit - c| / max|c|
    double magnitude = 0.0;  ///< max_m sum_j |term_j(m)| / max|c|
};

/// The fit of the rounded poles and residues against every tap v[m], evaluated in T.
template <class T>
FitQuality fit_quality(const std::vector<FittedPole>& poles, const std::vector<double>& v, double scale) {
    using C = std::complex<T>;
    FitQuality q;
    std::vector<C> power(poles.size(), C(1, 0));
    for (std::size_t m = 0; m < v.size(); ++m) {
        T f = 0, terms = 0;
        for (std::size_t j = 0; j < poles.size(); ++j) {
            const FittedPole& pole = poles[j];
            const T term = (pole.real ? 1 : 2) * times(C(pole.a.real(), pole.a.imag()), power[j]).real();
            f += term;
            terms += std::fabs(term);
            power[j] = times(power[j], C(pole.z.real(), pole.z.imag()));
        }
        q.error = std::max(q.error, static_cast<double>(std::fabs(f - v[m])) / scale);
        q.magnitude = std::max(q.magnitude, static_cast<double>(terms) / scale);
    }
    return q;
}

/// Whether the residues fitted in double already miss the tolerance by more than the long-double
/// fit can differ from them (the long-double QR takes 5 times as long; poles with |z|^W below
/// 1e30, as fit_segment() leaves them). Both solutions are backward stable, so their fits agree
/// to about 1e-16 sum_j |term_j| (1e-12 allowed), and rounding the terms to the scalar moves a
/// fit by at most eps/2 sum_j |term_j|: a miss by more than twice that and the tolerance fails
/// in long double too. So, in practice, does a fit whose terms are so large (eps sum_j |term_j|
/// above 1000 tolerance) that their rounding alone misses the tolerance: a long-double solution
/// much smaller takes a system singular to double precision (on every configuration in
/// configs/ and tests/, each candidate ruled out here also misses in long double).
bool misses_in_double(std::vector<FittedPole> poles, const std::vector<double>& v,
                      const std::vector<std::size_t>& every_tap, double scale, double eps,
                      const ExponentialFitOptions& o) {
    thread_local std::vector<double> columns;  // kept from call to call, as in least_squares()
    std::size_t cols = 0;
    residue_columns(poles, every_tap, 1, cols, columns);
    if (!fit_residues<double>(columns, cols, v, poles, o.scalar_is_double)) return false;
    for (const FittedPole& p : poles)
        if (!std::isfinite(p.a.real()) || !std::isfinite(p.a.imag())) return false;
    const FitQuality q = fit_quality<double>(poles, v, scale);
    if (q.error <= o.tolerance) return false;
    return q.error > 2 * o.tolerance + (2 * eps + 1e-12) * q.magnitude || eps * q.magnitude > 1000 * o.tolerance;
}

/// Whether no residues at all reach the tolerance with these poles, from a least-squares fit on
/// a subset of the taps alone: max_m |fit - c| over all taps is at least the RMS over the subset,
/// and that at least its least-squares RMS (less the fit's rounding, 1e-12 sum_j |term_j|). The
/// subset: every stride-th tap, and the first and last kEndTaps (where a kink's footprint
/// spoils a fit). It takes a fraction of the fit to all taps and rules out most orders below
/// the one that fits.
bool misses_on_subsample(const std::vector<FittedPole>& poles, const std::vector<double>& v, std::size_t stride,
                         double scale, const ExponentialFitOptions& o) {
    constexpr std::size_t kEndTaps = 16;
    std::vector<std::size_t> taps;
    for (std::size_t m = 0; m < v.size(); ++m)
        if (m % stride == 0 || m < kEndTaps || m + kEndTaps >= v.size()) taps.push_back(m);
    std::size_t cols = 0;
    std::vector<double> columns;
    residue_columns(poles, taps, stride, cols, columns);
    const std::size_t rows = taps.size();
    std::vector<double> b(rows), x;
    for (std::size_t i = 0; i < rows; ++i) b[i] = v[taps[i]];
    if (!least_squares<double>(columns, rows, cols, b, x)) return false;
    double squares = 0, magnitude = 0;
    for (std::size_t i = 0; i < rows; ++i) {
        double fit = 0, terms = 0;
        for (std::size_t j = 0; j < cols; ++j) {
            fit += columns[j * rows + i] * x[j];
            terms += std::fabs(columns[j * rows + i] * x[j]);
        }
        squares += (fit - b[i]) * (fit - b[i]);
        magnitude = std::max(magnitude, terms);
    }
    const double rms = std::sqrt(squares / static_cast<double>(rows));
    return std::isfinite(rms) && rms - 1e-12 * magnitude > o.tolerance * scale;
}

/// The block length for these poles (0 when none fits the rules).
std::size_t block_length(const FittedSegment& s, const ExponentialFitOptions& o, double& growth) {
    const double largest = largest_modulus(s.poles);
    std::size_t block = std::min(o.max_block, s.taps - 1);
    if (largest > 1.0)
        block = std::min(block, static_cast<std::size_t>(std::floor(std::log(o.max_block_growth) / std::log(largest))));
    growth = std::pow(std::max(largest, 1.0), static_cast<double>(block));
    if (block < 1 || s.taps <= block || (s.taps - 1) / block > block + 1) return 0;
    if (std::pow(std::max(largest, 1.0), static_cast<double>(s.taps + block)) > 1e30) return 0;
    return block;
}

struct SegmentAttempt {
    bool ok = false;
    FittedSegment segment;
    std::string reason;  ///< why the best order failed
};

SegmentAttempt fit_segment(const std::vector<double>& c, std::size_t lo, std::size_t taps, double scale,
                           const ExponentialFitOptions& o) {
    const std::vector<double> v(c.begin() + static_cast<std::ptrdiff_t>(lo),
                                c.begin() + static_cast<std::ptrdiff_t>(lo + taps));
    const double eps =
        o.scalar_is_double ? std::numeric_limits<double>::epsilon() : std::numeric_limits<float>::epsilon();
    std::vector<Real> columns;  // of the residue fit, kept from order to order
    std::vector<std::size_t> every_tap(taps);
    for (std::size_t m = 0; m < taps; ++m) every_tap[m] = m;
    SegmentAttempt best;
    best.reason = "no order up to max_order reaches the tolerance";
    for (std::size_t p = 1; p <= o.max_order && 3 * p <= taps; ++p) {
        for (std::size_t d : {std::max<std::size_t>(1, (taps - 1) / (4 * p)), std::size_t{1}}) {
            FittedSegment s;
            s.first_lag = lo;
            s.taps = taps;
            const std::vector<Complex> roots = prediction_poles(v, p, d);
            if (roots.empty()) continue;
            const std::vector<FittedPole> poles = classify_poles(roots);
            for (bool bracket : {false, true}) {
                s.poles = rounded_poles(poles, bracket, o.scalar_is_double);
                // No block length keeps |z|^(W + B) below 1e30 (block_length()), whatever the residues.
                if (std::pow(largest_modulus(s.poles), static_cast<double>(taps + 1)) > 1e30) continue;
                std::size_t cols = 0;  // 64 taps, or 8 per column of the fit, and the ends
                const std::size_t stride = std::max<std::size_t>(1, taps / std::max<std::size_t>(64, 8 * s.order()));
                if (stride > 1 && misses_on_subsample(s.poles, v, stride, scale, o)) continue;
                if (misses_in_double(s.poles, v, every_tap, scale, eps, o)) continue;
                residue_columns(s.poles, every_tap, 1, cols, columns);
                if (!fit_residues<Real>(columns, cols, v, s.poles, o.scalar_is_double)) continue;
                const FitQuality q = fit_quality<Real>(s.poles, v, scale);
                const double error = q.error, magnitude = q.magnitude;
                s.max_error = error;
                s.cancellation = magnitude;
                if (error > o.tolerance) continue;
                if (0.5 * eps * magnitude > 10.0 * o.tolerance) {
                    best.reason = "the terms cancel (sum |term| = " + std::to_string(magnitude) + " max|c|)";
                    continue;
                }
                s.block = block_length(s, o, s.block_growth);
                if (s.block == 0) {
                    best.reason = "no block length keeps |z|^B <= 8 with (W - 1)/B <= B + 1";
                    continue;
                }
                best.ok = true;
                best.segment = s;
                return best;
            }
        }
    }
    return best;
}

/// Runs shorter than this stay direct taps.
constexpr std::size_t kShortestRun = 16;

/// Where a run that cannot be fitted is cut (that entry becomes direct): the largest jump of
/// the second difference at least margin entries from either end. With a margin of 2, a kink
/// whose footprint (a few entries: the end weights of a quadrature) lies at the run's end is
/// trimmed off, instead of staying at the end of every half the run is split into.
std::size_t weakest_point(const std::vector<double>& c, std::size_t lo, std::size_t taps, std::size_t margin) {
    std::size_t best = lo + taps / 2;
    Real largest = -1;
    for (std::size_t l = lo + margin; l + margin < lo + taps; ++l) {
        const Real d2 = static_cast<Real>(c[l - 1]) - 2 * static_cast<Real>(c[l]) + c[l + 1];
        const Real left = static_cast<Real>(c[l - 2]) - 2 * static_cast<Real>(c[l - 1]) + c[l];
        const Real right = static_cast<Real>(c[l]) - 2 * static_cast<Real>(c[l + 1]) + c[l + 2];
        const Real r = std::fabs(d2 - (left + right) / 2);
        if (r > largest) {
            largest = r;
            best = l;
        }
    }
    return best;
}

}  // namespace

std::size_t FittedSegment::order() const {
    std::size_t n = 0;
    for (const FittedPole& p : poles) n += p.real ? 1 : 2;
    return n;
}

long double fitted_coefficient(const FittedSegment& segment, std::size_t m) {
    Real f = 0;
    for (const FittedPole& p : segment.poles)
        f += (p.real ? 1 : 2) *
             (Complex(p.a.real(), p.a.imag()) * std::pow(Complex(p.z.real(), p.z.imag()), static_cast<Real>(m))).real();
    return f;
}

std::vector<std::size_t> find_kinks(const std::vector<double>& c, double tolerance) {
    const std::size_t n = c.size();
    std::vector<std::size_t> kinks;
    if (n < 12) return kinks;
    double largest = 0.0;
    for (double x : c) largest = std::max(largest, std::fabs(x));
    std::vector<Real> d2(n, 0.0L), r(n, 0.0L);
    for (std::size_t l = 1; l + 1 < n; ++l)
        d2[l] = static_cast<Real>(c[l - 1]) - 2 * static_cast<Real>(c[l]) + c[l + 1];
    for (std::size_t l = 2; l + 2 < n; ++l) r[l] = std::fabs(d2[l] - (d2[l - 1] + d2[l + 1]) / 2);
    const Real floor = static_cast<Real>(kKinkFloor * tolerance) * largest;
    for (std::size_t l = 2; l + 2 < n; ++l) {
        const Real before = l >= 6 ? r[l - 4] : 0.0L;
        const Real after = l + 6 < n ? r[l + 4] : 0.0L;
        if (r[l] > floor && r[l] > 20 * std::max(before, after)) kinks.push_back(l);
    }
    return kinks;
}

ExponentialFit fit_exponential_history(const std::vector<double>& c, const ExponentialFitOptions& options) {
    ExponentialFit fit;
    const std::size_t n = c.size();
    double scale = 0.0;
    for (double x : c) scale = std::max(scale, std::fabs(x));
    fit.kinks = find_kinks(c, options.tolerance);
    // Direct: entry 0, the last entry (the recursion reads lag lo + W) and the flagged entries (a
    // kink flags itself and its two neighbours).
    std::vector<bool> direct(n, false);
    if (n > 0) direct[0] = direct[n - 1] = true;
    for (std::size_t k : fit.kinks) direct[k] = true;
    struct Run {
        std::size_t lo, taps;
        std::size_t trims;  ///< ends cut off in a row to get it (at most kTrims, then cut inside)
    };
    std::vector<Run> runs;  // smooth runs [lo, lo + taps)
    for (std::size_t l = 0; l < n;) {
        if (direct[l]) {
            ++l;
            continue;
        }
        std::size_t end = l;
        while (end < n && !direct[end]) ++end;
        runs.push_back({l, end - l, 0});
        l = end;
    }
    std::vector<bool> in_segment(n, false);
    while (!runs.empty()) {
        const auto [lo, taps, trims] = runs.back();
        runs.pop_back();
        if (scale == 0.0 || taps < kShortestRun) continue;  // too short to pay: direct
        SegmentAttempt attempt = fit_segment(c, lo, taps, scale, options);
        if (attempt.ok) {
            for (std::size_t l = lo; l < lo + taps; ++l) in_segment[l] = true;
            fit.max_error = std::max(fit.max_error, attempt.segment.max_error);
            fit.segments.push_back(attempt.segment);
        } else if (taps >= 64) {
            // A piece shorter than kShortestRun stays direct. A run is trimmed at most kTrims times
            // in a row (a kink's footprint takes a few), so that a failure not due to an end
            // halves it, in a bounded number of fits.
            constexpr std::size_t kTrims = 4;
            const std::size_t cut = weakest_point(c, lo, taps, trims < kTrims ? 2 : kShortestRun);
            const std::size_t before = cut - lo, after = lo + taps - cut - 1;
            const std::size_t next = before < kShortestRun || after < kShortestRun ? trims + 1 : 0;
            runs.push_back({lo, before, next});
            runs.push_back({cut + 1, after, next});
        } else {
            fit.fallbacks.push_back({lo, taps, attempt.reason});
        }
    }
    std::sort(fit.segments.begin(), fit.segments.end(),
              [](const FittedSegment& a, const FittedSegment& b) { return a.first_lag < b.first_lag; });
    std::sort(fit.fallbacks.begin(), fit.fallbacks.end(),
              [](const DirectRun& a, const DirectRun& b) { return a.first_lag < b.first_lag; });
    for (std::size_t l = 0; l < n; ++l)
        if (!in_segment[l] && c[l] != 0.0) fit.direct_lags.push_back(l);
    return fit;
}

}  // namespace pide::gains
