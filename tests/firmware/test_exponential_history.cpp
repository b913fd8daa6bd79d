// The block recursion of exponential_history.hpp against direct FIR sums of
// the coefficients it stands for (c_{lo+m} = sum Re(a z^m), formed here in
// long double from the same poles and residues, independently of the
// recursion's powers and Horner):
// - in double, for a sweep of window and block lengths (every lead length e,
//   n = 1 and n - 1 = B included), to 1e-12;
// - in float over 1e6 steps of a random walk, steps and noise, on poles up to
//   |z| = 1.016 per step, against the double FIR: at most 1e-6 of max |H|, no
//   growth over the run, and for the walk and the noise at most 1.5 times the
//   error of the direct float FIR (8 lanes) in the same run;
// - a spike (1e30, and the largest float, which overflows the sums) is gone
//   W + B steps after it entered the window;
// - exponential_prime on a ring full of history gives the recursion's state
//   (the first steps already agree);
// - the power carried in two floats (compensated_power) follows z^p to 2^-30.
#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <algorithm>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "pide/dot_product.hpp"
#include "pide/exponential_history.hpp"
#include "pide/history_ring.hpp"

namespace {

struct Pole {
    std::complex<double> z;
    std::complex<double> a;
    bool real;
};

struct SegmentSpec {
    std::uint32_t first_lag, taps, block;
    std::vector<Pole> poles;  // real poles first
};

// The tables of a set of segments (plus direct taps) and the coefficients they stand for.
template <class Scalar>
struct Fixture {
    std::size_t ring_slots = 0;
    std::vector<pide::ExponentialSegment> segments;
    std::vector<pide::RealMode<Scalar>> real_modes;
    std::vector<pide::PairMode<Scalar>> pair_modes;
    std::vector<std::uint32_t> direct_block_lags;  // blocks of direct taps (pide::ExponentialTables)
    std::vector<Scalar> direct_block_coefficients;
    std::vector<long double> coefficients;  // per ring entry, exact for the rounded poles and residues
    std::vector<Scalar> state;
    std::vector<std::uint32_t> phases;

    Fixture(std::size_t slots, const std::vector<SegmentSpec>& specs, const std::vector<std::uint32_t>& lags,
            const std::vector<double>& direct)
        : ring_slots(slots), coefficients(slots, 0.0L) {
        for (const SegmentSpec& spec : specs) {
            pide::ExponentialSegment g{spec.first_lag, spec.taps, spec.block, 0, 0};
            for (const Pole& p : spec.poles) (p.real ? g.real_mode_count : g.pair_mode_count) += 1;
            REQUIRE(g.valid());
            REQUIRE(spec.first_lag + spec.taps < slots);
            segments.push_back(g);
            for (const Pole& p : spec.poles) {
                // A growing mode's residue is scaled so that |a z^m| <= |a| over the window, as in a fit
                // of a bounded kernel. Pole and residue are rounded to Scalar: the coefficients are
                // those of the stored values.
                const double growth = std::pow(std::max(1.0, std::abs(p.z)), spec.taps - 1);
                const std::complex<double> z(static_cast<double>(static_cast<Scalar>(p.z.real())),
                                             static_cast<double>(static_cast<Scalar>(p.z.imag())));
                const std::complex<double> a(static_cast<double>(static_cast<Scalar>(p.a.real() / growth)),
                                             static_cast<double>(static_cast<Scalar>(p.a.imag() / growth)));
                if (p.real)
                    real_modes.push_back(pide::make_real_mode<Scalar>(z.real(), a.real(), g));
                else
                    pair_modes.push_back(pide::make_pair_mode<Scalar>({z.real(), z.imag()}, {a.real(), a.imag()}, g));
                const std::complex<long double> zl(z.real(), z.imag()), al(a.real(), a.imag());
                std::complex<long double> power(1.0L, 0.0L);
                for (std::uint32_t m = 0; m < spec.taps; ++m, power *= zl)
                    coefficients[spec.first_lag + m] += (p.real ? 1.0L : 2.0L) * (al * power).real();
            }
        }
        for (std::size_t d = 0; d < lags.size(); ++d)
            coefficients[lags[d]] += static_cast<long double>(static_cast<Scalar>(direct[d]));
        const auto lag_at = [&](std::size_t d) { return lags[d]; };
        const auto coefficient_at = [&](std::size_t d) { return direct[d]; };
        direct_block_lags.resize(pide::direct_block_count(lag_at, lags.size()));
        direct_block_coefficients.resize(pide::kDirectBlockLags * direct_block_lags.size());
        pide::fill_direct_blocks(lags.size(), lag_at, coefficient_at, direct_block_lags.data(),
                                 direct_block_coefficients.data());
        state.assign(pide::exponential_state_words(segments.data(), segments.size()), Scalar(0));
        phases.assign(pide::kSegmentPhaseWords * segments.size(), 0);
    }
    pide::ExponentialTables<Scalar> tables() const {
        return {segments.data(),         segments.size(),          real_modes.data(),
                pair_modes.data(),       direct_block_lags.data(), direct_block_coefficients.data(),
                direct_block_lags.size()};
    }
    pide::ExponentialBuffers<Scalar> buffers() { return {state.data(), phases.data()}; }
};

// A ring with the record of every pushed value (oldest first).
template <class Scalar>
struct Ring {
    std::vector<Scalar> words;
    std::size_t slots, head = 0;
    explicit Ring(std::size_t n) : words(pide::ring_storage_words(n), Scalar(0)), slots(n) {}
    void push(Scalar x) {
        head = pide::ring_previous_slot(head, slots);
        words[head] = x;
        pide::ring_refresh_mirror(words.data(), slots);
    }
    Scalar entry(std::size_t i) const { return words[(head + i) % slots]; }
};

long double exact_sum(const std::vector<long double>& c, const std::vector<double>& record, std::size_t k) {
    long double s = 0;
    for (std::size_t i = 0; i < c.size() && i <= k; ++i) s += c[i] * static_cast<long double>(record[k - i]);
    return s;
}

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Input k of a signal: 0 random walk, 1 steps, 2 noise (|x| <= about 1).
struct Signal {
    std::mt19937_64 rng{12345};
    double walk = 0.0, level = 0.0;
    double next(int kind) {
        if (kind == 0) {
            walk += 0.02 * (uniform(rng) - 0.5);
            walk *= 0.9999;
            return walk;
        }
        if (kind == 1) {
            if (uniform(rng) < 0.002) level = 2.0 * uniform(rng) - 1.0;
            return level;
        }
        return 2.0 * uniform(rng) - 1.0;
    }
};

// Poles like a smooth kernel's fit: |z| from 0.97 to 1.016, pairs slowly turning.
std::vector<SegmentSpec> paper_like_segments() {
    const double s = 1e-3;
    return {
        {2,
         997,
         50,
         {{1.0, 0.9 * s, true},
          {0.997, -0.4 * s, true},
          {1.003, 0.05 * s, true},
          {0.97, 0.3 * s, true},
          {std::polar(1.016, 0.004), {0.01 * s, -0.02 * s}, false},
          {std::polar(0.995, 0.012), {0.2 * s, 0.1 * s}, false}}},
        {1000,
         1001,
         48,
         {{1.0, 1.2 * s, true},
          {1.008, -0.01 * s, true},
          {0.99, 0.5 * s, true},
          {std::polar(1.012, 0.006), {0.03 * s, 0.01 * s}, false},
          {std::polar(0.998, 0.02), {-0.3 * s, 0.2 * s}, false}}},
    };
}

template <class Scalar>
Fixture<Scalar> paper_like_fixture() {
    return Fixture<Scalar>(2004, paper_like_segments(), {0, 1, 999, 2001, 2002},
                           {0.4e-3, 1.1e-3, 0.2e-3, -0.3e-3, 0.1e-3});
}

}  // namespace

TEST_CASE("exponential history: double recursion equals the FIR for every window, block and lead length") {
    for (std::uint32_t block = 1; block <= 6; ++block) {
        for (std::uint32_t taps = block + 1; taps <= block * (block + 2) + 1; ++taps) {
            const pide::ExponentialSegment probe{0, taps, block, 1, 0};
            if (!probe.valid()) continue;
            CAPTURE(block);
            CAPTURE(taps);
            const std::uint32_t lo = taps % 3;
            Fixture<double> f(
                lo + taps + 2,
                {{lo, taps, block, {{1.05, 0.7, true}, {-0.9, 0.2, true}, {std::polar(1.1, 0.7), {0.3, -0.1}, false}}}},
                {static_cast<std::uint32_t>(lo + taps + 1)}, {0.25});
            Ring<double> ring(f.ring_slots);
            pide::exponential_reset(f.tables(), f.buffers());
            Signal signal;
            std::vector<double> record;
            double worst = 0.0, scale = 0.0;
            for (std::size_t k = 0; k < 6 * (taps + block) + 20; ++k) {
                record.push_back(signal.next(2));
                ring.push(record.back());
                const double h =
                    pide::exponential_step(f.tables(), f.buffers(), ring.words.data(), ring.slots, ring.head);
                const long double ref = exact_sum(f.coefficients, record, k);
                worst = std::fmax(worst, std::fabs(h - static_cast<double>(ref)));
                scale = std::fmax(scale, std::fabs(static_cast<double>(ref)));
            }
            CHECK(worst <= 1e-12 * scale);
        }
    }
}

TEST_CASE("exponential history: float over 1e6 steps against the double FIR, at most 1.5x the float FIR's error") {
    Fixture<float> f = paper_like_fixture<float>();
    std::vector<float> fir(pide::ring_coefficient_words(f.ring_slots), 0.0f);
    for (std::size_t i = 0; i < f.ring_slots; ++i) fir[i] = static_cast<float>(f.coefficients[i]);
    const std::size_t steps_per_signal = 333334;
    const std::size_t check_every = 7;  // the direct sums at every 7th step
    for (int kind = 0; kind < 3; ++kind) {
        CAPTURE(kind);
        Ring<float> ring(f.ring_slots);
        std::vector<double> history(f.ring_slots, 0.0);  // double copy of the ring, entry order
        std::size_t history_head = 0;
        pide::exponential_reset(f.tables(), f.buffers());
        Signal signal;
        double worst_exponential = 0.0, worst_fir = 0.0, scale = 0.0, worst_first_half = 0.0;
        for (std::size_t k = 0; k < steps_per_signal; ++k) {
            const float x = static_cast<float>(signal.next(kind));
            ring.push(x);
            history_head = pide::ring_previous_slot(history_head, f.ring_slots);
            history[history_head] = static_cast<double>(x);
            const float h = pide::exponential_step(f.tables(), f.buffers(), ring.words.data(), ring.slots, ring.head);
            if (k % check_every != 0) continue;
            long double ref = 0;
            for (std::size_t i = 0; i < f.ring_slots; ++i)
                ref += f.coefficients[i] * static_cast<long double>(history[(history_head + i) % f.ring_slots]);
            pide::DotLanes<float> lanes;
            pide::ring_accumulate(lanes, fir.data(), ring.words.data(), ring.slots, ring.head);
            const double r = static_cast<double>(ref);
            worst_exponential = std::fmax(worst_exponential, std::fabs(static_cast<double>(h) - r));
            worst_fir = std::fmax(worst_fir, std::fabs(static_cast<double>(pide::lanes_total(lanes)) - r));
            scale = std::fmax(scale, std::fabs(r));
            if (k < steps_per_signal / 2) worst_first_half = worst_exponential;
        }
        MESSAGE("signal " << kind << ": exponential " << worst_exponential / scale << ", direct float FIR "
                          << worst_fir / scale << " of max |H| = " << scale);
        CHECK(worst_exponential <= 1.5 * worst_fir);
        CHECK(worst_exponential <= 1e-6 * scale);
        CHECK(worst_exponential <= 2.0 * worst_first_half);  // no growth in the second half
    }
}

TEST_CASE("exponential history: the power Z + Z_low follows z^p far below a float's rounding") {
    // compensated_power() carries z^p as two floats: after 100 products the pair is within 2^-30
    // of z^p (relative), where the product chain rounded to one float drifts by about
    // sqrt(p) 2^-24.
    for (const float z : {0.9996f, 1.0008f, 0.97f, 1.016f, -0.93f}) {
        CAPTURE(z);
        float high = 1.0f, low = 0.0f;
        long double exact = 1.0L;
        double worst = 0.0;
        for (int p = 1; p <= 100; ++p) {
            const pide::detail::CompensatedPower<float> next = pide::detail::compensated_power(z, high, low);
            high = next.high;
            low = next.low;
            exact *= static_cast<long double>(z);
            const long double sum = static_cast<long double>(high) + static_cast<long double>(low);
            worst = std::fmax(worst, static_cast<double>(std::fabs(sum - exact) / std::fabs(exact)));
        }
        CHECK(worst <= 0x1.0p-30);
    }
}

TEST_CASE("exponential history: a spike is flushed W + B steps after it entered the window") {
    for (const float spike : {1e30f, FLT_MAX}) {
        CAPTURE(spike);
        Fixture<float> f = paper_like_fixture<float>();
        Ring<float> ring(f.ring_slots);
        pide::exponential_reset(f.tables(), f.buffers());
        Signal signal;
        std::vector<double> record;
        const std::size_t spike_step = 3000;
        // Every segment's window has let the spike go W + B steps after it reached lo.
        std::size_t clean_from = 0;
        for (const pide::ExponentialSegment& g : f.segments)
            clean_from = std::max<std::size_t>(clean_from, spike_step + g.first_lag + g.tap_count + g.block_length);
        double worst_after = 0.0, scale = 0.0;
        bool disturbed = false;
        for (std::size_t k = 0; k < clean_from + 3000; ++k) {
            const float x = k == spike_step ? spike : static_cast<float>(signal.next(0));
            record.push_back(k == spike_step ? 0.0 : static_cast<double>(x));
            ring.push(x);
            const float h = pide::exponential_step(f.tables(), f.buffers(), ring.words.data(), ring.slots, ring.head);
            const double r = static_cast<double>(exact_sum(f.coefficients, record, k));
            if (k > spike_step && k < spike_step + 100)
                disturbed = disturbed || !(std::fabs(static_cast<double>(h) - r) < 1.0);
            if (k >= clean_from) {
                worst_after =
                    std::fmax(worst_after, std::isfinite(h) ? std::fabs(static_cast<double>(h) - r) : HUGE_VAL);
                scale = std::fmax(scale, std::fabs(r));
            }
        }
        CHECK(disturbed);  // the spike did reach the sum
        CHECK(worst_after <= 3e-6 * scale);
    }
}

TEST_CASE("exponential history: prime on a full ring continues like the recursion") {
    Fixture<double> f = paper_like_fixture<double>();
    Ring<double> ring(f.ring_slots);
    Signal signal;
    std::vector<double> record;
    for (std::size_t k = 0; k < f.ring_slots + 50; ++k) {
        record.push_back(signal.next(0));
        ring.push(record.back());
    }
    pide::exponential_prime(f.tables(), f.buffers(), ring.words.data(), ring.slots, ring.head);
    double worst = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < 1000; ++k) {
        record.push_back(signal.next(0));
        ring.push(record.back());
        const double h = pide::exponential_step(f.tables(), f.buffers(), ring.words.data(), ring.slots, ring.head);
        const double r = static_cast<double>(exact_sum(f.coefficients, record, record.size() - 1));
        worst = std::fmax(worst, std::fabs(h - r));
        scale = std::fmax(scale, std::fabs(r));
    }
    CHECK(worst <= 1e-11 * scale);
}
