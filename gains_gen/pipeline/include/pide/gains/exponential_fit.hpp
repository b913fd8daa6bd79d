// pide/gains/exponential_fit.hpp - a history coefficient array as sums of
// exponentials per smooth segment, for pide/exponential_history.hpp.
//
//     c[lo + m] ~ sum_j Re(a_j z_j^m) (real poles)  +  2 Re(a_j z_j^m) (complex pairs),  m < W
//
// 1. Kinks: find_kinks() flags entry l where the jump of the second
//    difference, r_l = |d2_l - (d2_{l-1} + d2_{l+1})/2|, stands out of its
//    neighbourhood (r_l > 20 max(r_{l-4}, r_{l+4}) and above
//    kKinkFloor tolerance max|c|: a smaller kink changes the array by less
//    than the tolerance over a segment, and the noise of a computed array,
//    1e-12 for the outlet filters, would otherwise cut it every few dozen
//    taps); that catches a jump of the first derivative and the quadrature's
//    end weights alike. The flagged entries, and the first and last entry,
//    stay direct taps; the runs between them are the segments.
// 2. Poles per segment, for order p = 1, 2, ...: linear prediction of order p
//    on every d-th sample (d = floor((W - 1) / (4 p)), at least 1, so that the
//    p poles near 1 are spread apart), least squares by Householder QR in long
//    double; the roots of its polynomial (Durand-Kerner until the values are
//    at the rounding level of their evaluation, Newton polish) are z^d, and z
//    their principal d-th roots.
// 3. The poles are rounded to the header's scalar, the residues fitted to all
//    W taps by least squares with the rounded poles, then rounded too.
// 4. Checks, on every tap of the segment, with the rounded values:
//    max |fit - c| <= tolerance max|c| (max over the whole array);
//    cancellation: (scalar eps / 2) max_m sum_j |term_j(m)| <= 10 tolerance max|c|;
//    a block length B <= 100 with max |z|^B <= 8 and (W - 1)/B <= B + 1;
//    |z|^(W + B) below 1e30. The lowest order that passes is kept. The
//    long-double residue fit runs only for the candidates that may pass:
//    poles with |z|^(W + 1) above 1e30 are dropped first, then those whose
//    least-squares fit on a subsample of the taps (every stride-th and the
//    first and last 16) already misses the tolerance in RMS (a lower bound of
//    the error of any residues), then those whose fit in double misses it by
//    more than the rounding of the terms. None up
//    to max_order: a run of 64 taps or more is cut at its largest jump of
//    the second difference (that entry direct; a piece under 16 taps
//    direct too, so a kink's footprint at a run's end is trimmed off; after
//    4 such trims in a row, at the largest jump 16 entries or more inside),
//    a shorter one stays direct, with the reason in the report.
#pragma once

#include <complex>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pide/exponential_history.hpp"

namespace pide::gains {

struct ExponentialFitOptions {
    double tolerance = 1e-7;        ///< max fit error relative to max|c| (history_tolerance)
    bool scalar_is_double = false;  ///< the header's scalar (poles and residues are rounded to it)
    std::size_t max_order = 16;     ///< poles per segment (a pair counts 2)
    std::size_t max_block = 100;    ///< B at most
    double max_block_growth = 8.0;  ///< |z|^B at most
};

struct FittedPole {
    std::complex<double> z;  ///< rounded to the scalar
    std::complex<double> a;  ///< rounded; a pair stands for a, conj(a) (coefficient 2 Re(a z^m))
    bool real = true;
};

struct FittedSegment {
    std::size_t first_lag = 0;      ///< lo, an entry of the array
    std::size_t taps = 0;           ///< W
    std::size_t block = 0;          ///< B
    std::vector<FittedPole> poles;  ///< real poles first
    double max_error = 0.0;         ///< max |fit - c| / max|c|, every tap
    double cancellation = 0.0;      ///< max_m sum_j |term_j(m)| / max|c|
    double block_growth = 0.0;      ///< max |z|^B
    std::size_t order() const;      ///< poles, a pair counting 2
};

/// A run of taps left direct, and why.
struct DirectRun {
    std::size_t first_lag = 0;
    std::size_t taps = 0;
    std::string reason;
};

struct ExponentialFit {
    std::vector<FittedSegment> segments;   ///< by first_lag
    std::vector<std::size_t> direct_lags;  ///< increasing; every entry not in a segment
    std::vector<DirectRun> fallbacks;      ///< runs of W > B taps not fitted, or (auto) cheaper as dot products
    std::vector<std::size_t> kinks;        ///< the entries find_kinks() flagged
    double max_error = 0.0;                ///< over the segments, relative to max|c|
};

/// r_l of a kink at least this times the tolerance (relative to max|c|), step 1.
inline constexpr double kKinkFloor = 1e-3;

/// Entries of c where the smoothness breaks by more than the fit's tolerance allows (above).
std::vector<std::size_t> find_kinks(const std::vector<double>& c, double tolerance);

/// The fit of one coefficient array (all of it: entry i is ring entry i).
ExponentialFit fit_exponential_history(const std::vector<double>& c, const ExponentialFitOptions& options);

/// sum over the poles of a segment at tap m (long double, from the rounded values).
long double fitted_coefficient(const FittedSegment& segment, std::size_t m);

/// A fitted segment as the firmware describes it: its lags, block length and mode counts.
inline pide::ExponentialSegment firmware_segment(const FittedSegment& s) {
    pide::ExponentialSegment g{static_cast<std::uint32_t>(s.first_lag), static_cast<std::uint32_t>(s.taps),
                               static_cast<std::uint32_t>(s.block), 0, 0};
    for (const FittedPole& p : s.poles) (p.real ? g.real_mode_count : g.pair_mode_count) += 1;
    return g;
}

/// The fit as the firmware's tables (pide/exponential_history.hpp), direct
/// taps taking their coefficients from c; view() points into this object.
template <class Scalar>
struct ExponentialHistoryTables {
    std::vector<pide::ExponentialSegment> segments;
    std::vector<pide::RealMode<Scalar>> real_modes;
    std::vector<pide::PairMode<Scalar>> pair_modes;
    std::vector<std::uint32_t> direct_block_lags;  ///< blocks of direct taps (pide::ExponentialTables)
    std::vector<Scalar> direct_block_coefficients;

    ExponentialHistoryTables(const ExponentialFit& fit, const std::vector<double>& c) {
        for (const FittedSegment& s : fit.segments) {
            const pide::ExponentialSegment g = firmware_segment(s);
            segments.push_back(g);
            for (const FittedPole& p : s.poles) {
                if (p.real)
                    real_modes.push_back(pide::make_real_mode<Scalar>(p.z.real(), p.a.real(), g));
                else
                    pair_modes.push_back(
                        pide::make_pair_mode<Scalar>({p.z.real(), p.z.imag()}, {p.a.real(), p.a.imag()}, g));
            }
        }
        const auto lag_at = [&](std::size_t d) { return fit.direct_lags[d]; };
        const auto coefficient_at = [&](std::size_t d) { return c[fit.direct_lags[d]]; };
        direct_block_lags.resize(pide::direct_block_count(lag_at, fit.direct_lags.size()));
        direct_block_coefficients.resize(pide::kDirectBlockLags * direct_block_lags.size());
        pide::fill_direct_blocks(fit.direct_lags.size(), lag_at, coefficient_at, direct_block_lags.data(),
                                 direct_block_coefficients.data());
    }
    pide::ExponentialTables<Scalar> view() const {
        return {segments.data(),         segments.size(),          real_modes.data(),
                pair_modes.data(),       direct_block_lags.data(), direct_block_coefficients.data(),
                direct_block_lags.size()};
    }
    std::size_t state_words() const { return pide::exponential_state_words(segments.data(), segments.size()); }
};

}  // namespace pide::gains
