// The padded ring of history_ring.hpp against a plain record of the pushed
// values: for every length n = 1..40 (n < 7 included, where the mirror wraps
// onto itself), rings of rows, and every head position, ring_accumulate
// equals the direct sum over lags, reads only the ring's storage and its
// coefficient table, and performs exactly ring_coefficient_words(n)
// multiply-adds whatever the head; lengths on both sides of the one-loop
// limit (kSelectedRingBlocks) take both ways of reading the two runs.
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

// Pushes `pushes` rows of `width` values into a ring of `rows` rows and checks
// ring_accumulate after every push. Storage and coefficient table both sit
// between NaN guards, so a read outside either poisons the result.
void check_ring_of_rows(std::size_t rows, std::size_t width, std::size_t pushes) {
    const std::size_t n = rows * width;
    const std::size_t guard = 16;
    std::vector<Counted> table(pide::ring_coefficient_words(n) + 2 * guard, Counted(std::nan("")));
    Counted* coefficients = table.data() + guard;
    for (std::size_t i = 0; i < pide::ring_coefficient_words(n); ++i)
        coefficients[i] = Counted(i < n ? 1.0 + 0.5 * static_cast<double>(i % 5) : 0.0);
    std::vector<Counted> words(pide::ring_storage_words(n) + 2 * guard, Counted(std::nan("")));
    Counted* ring = words.data() + guard;
    for (std::size_t i = 0; i < pide::ring_storage_words(n); ++i) ring[i] = Counted(0.0);
    std::vector<std::vector<double>> pushed;  // pushed[r] = row r, oldest first
    std::size_t row_head = 0;
    for (std::size_t k = 0; k < pushes; ++k) {
        row_head = pide::ring_previous_slot(row_head, rows);
        std::vector<double> row(width);
        for (std::size_t j = 0; j < width; ++j) {
            row[j] = value_of(k * width + j);
            ring[row_head * width + j] = Counted(row[j]);
        }
        pide::ring_refresh_mirror(ring, n);
        pushed.push_back(row);

        double expected = 0;  // coefficient l*width + j meets sensor j of the row l periods back
        for (std::size_t l = 0; l < rows; ++l)
            for (std::size_t j = 0; j < width; ++j)
                expected += coefficients[l * width + j].v * (l <= k ? pushed[k - l][j] : 0.0);
        pide::DotLanes<Counted> acc;
        g_multiply_adds = 0;
        pide::ring_accumulate(acc, coefficients, ring, n, row_head * width);
        CHECK(g_multiply_adds == pide::ring_coefficient_words(n));
        const double got = pide::lanes_total(acc).v;
        REQUIRE(std::isfinite(got));
        CHECK(std::fabs(got - expected) <= 1e-12 * (1.0 + std::fabs(expected)));
    }
}

}  // namespace

TEST_CASE("padded ring: every length 1..40 and head against the direct lag sum, constant multiply-adds") {
    for (std::size_t n = 1; n <= 40; ++n) {
        CAPTURE(n);
        check_ring_of_rows(n, 1, 3 * n + 9);
    }
}

TEST_CASE("padded ring: lengths around the one-loop limit (kSelectedRingBlocks), both reads, every head") {
    const std::size_t limit = pide::kSelectedRingBlocks * pide::kDotBlock;
    for (std::size_t n : {limit - 7, limit - 1, limit, limit + 1, limit + 8, limit + 9}) {
        CAPTURE(n);
        check_ring_of_rows(n, 1, 2 * n + 9);
    }
}

TEST_CASE("padded ring of rows: rows 1..5 x width 1..10 (rows x width below 7 included)") {
    for (std::size_t rows = 1; rows <= 5; ++rows)
        for (std::size_t width = 1; width <= 10; ++width) {
            CAPTURE(rows);
            CAPTURE(width);
            check_ring_of_rows(rows, width, 3 * rows + 4);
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
