// The padded ring of history_ring.hpp against a plain record of the pushed
// values: for every length n = 1..40 (n < 7 included, where the mirror wraps
// onto itself) and every head position, ring_accumulate equals the direct sum
// over lags, reads only the ring's storage, and performs exactly
// ring_coefficient_words(n) multiply-adds whatever the head.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "pide/dot_product.hpp"
#include "pide/history_ring.hpp"

namespace {

// A scalar that counts the multiply-adds done with it.
std::size_t g_multiply_adds = 0;
struct Counted {
    double v = 0;
    Counted() = default;
    explicit Counted(double x) : v(x) {}
    friend Counted operator*(Counted a, Counted b) { return Counted(a.v * b.v); }
    Counted& operator+=(Counted x) {
        ++g_multiply_adds;
        v += x.v;
        return *this;
    }
    friend Counted operator+(Counted a, Counted b) { return Counted(a.v + b.v); }
};

double value_of(std::size_t i) { return std::sin(0.37 * static_cast<double>(i) + 0.1) + 0.01 * static_cast<double>(i); }

}  // namespace

TEST_CASE("padded ring: every length and head against the direct lag sum, constant multiply-adds") {
    for (std::size_t n = 1; n <= 40; ++n) {
        CAPTURE(n);
        std::vector<Counted> coefficients(pide::ring_coefficient_words(n));
        for (std::size_t l = 0; l < n; ++l) coefficients[l] = Counted(1.0 + 0.5 * static_cast<double>(l % 5));
        // Guard words around the storage: a read outside it would pick up a NaN.
        const std::size_t guard = 16;
        std::vector<Counted> words(pide::ring_storage_words(n) + 2 * guard, Counted(std::nan("")));
        Counted* ring = words.data() + guard;
        for (std::size_t i = 0; i < pide::ring_storage_words(n); ++i) ring[i] = Counted(0.0);
        std::vector<double> pushed;
        std::size_t head = 0;
        for (std::size_t k = 0; k < 3 * n + 9; ++k) {
            head = pide::ring_previous_slot(head, n);
            ring[head] = Counted(value_of(k));
            pide::ring_refresh_mirror(ring, n);
            pushed.push_back(value_of(k));

            double expected = 0;
            for (std::size_t l = 0; l < n; ++l)
                expected += coefficients[l].v * (l < pushed.size() ? pushed[pushed.size() - 1 - l] : 0.0);
            pide::DotLanes<Counted> acc;
            g_multiply_adds = 0;
            pide::ring_accumulate(acc, coefficients.data(), ring, n, head);
            CHECK(g_multiply_adds == pide::ring_coefficient_words(n));
            const double got = pide::lanes_total(acc).v;
            REQUIRE(std::isfinite(got));
            CHECK(std::fabs(got - expected) <= 1e-12 * (1.0 + std::fabs(expected)));
        }
    }
}

TEST_CASE("dot: every length 0..40 (whole blocks and tails) against the plain sum") {
    for (std::size_t n = 0; n <= 40; ++n) {
        std::vector<double> a(n), b(n);
        double expected = 0;
        for (std::size_t i = 0; i < n; ++i) {
            a[i] = value_of(i);
            b[i] = value_of(3 * i + 1);
            expected += a[i] * b[i];
        }
        CAPTURE(n);
        CHECK(std::fabs(pide::dot(a.data(), b.data(), n) - expected) <= 1e-13 * (1.0 + std::fabs(expected)));
    }
}
