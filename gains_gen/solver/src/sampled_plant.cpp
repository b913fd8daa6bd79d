#include "sampled_plant.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace pide::solver::detail {

SampledPlant sample_plant(const Plant& plant, std::size_t grid, const SolveOptions& options) {
    if (!plant.c || !plant.f) throw std::invalid_argument("pide::solver: plant needs both c and f");
    SampledPlant sampled;
    sampled.grid = grid;
    sampled.step = 1.0 / static_cast<double>(grid);
    const std::size_t nodes = grid + 1;
    sampled.c_nodes.resize(nodes);
    for (std::size_t i = 0; i < nodes; ++i) sampled.c_nodes[i] = plant.c(static_cast<double>(i) * sampled.step);

    if (options.allow_low_rank) {
        const std::size_t max_rank = std::min(kMaxCrossRank, std::max(kMaxLowRank, grid / 4));
        sampled.low_rank = cross_approximation(plant.f, grid, options.low_rank_tolerance, max_rank);
    }
    sampled.f_diagonal.resize(nodes);
    if (sampled.low_rank) {
        LowRank& factors = *sampled.low_rank;
        for (std::size_t j = 0; j < nodes; ++j) {
            double value = 0.0;
            for (std::size_t r = 0; r < factors.rank; ++r) value += factors.a[r][j] * factors.b[r][j];
            sampled.f_diagonal[j] = value;
        }
        // Zero factors up to the compiled rank: they add exact zeros.
        factors.a.resize(padded_rank(factors.rank), std::vector<double>(nodes, 0.0));
        factors.b.resize(padded_rank(factors.rank), std::vector<double>(nodes, 0.0));
    } else {
        std::vector<double> f_by_y(nodes * nodes);
        for (std::size_t j = 0; j < nodes; ++j) {
            const double y = static_cast<double>(j) * sampled.step;
            for (std::size_t i = 0; i < nodes; ++i)
                f_by_y[j * nodes + i] = plant.f(static_cast<double>(i) * sampled.step, y);
        }
        for (std::size_t j = 0; j < nodes; ++j) sampled.f_diagonal[j] = f_by_y[j * nodes + j];
        sampled.f_by_y = std::move(f_by_y);
    }
    sampled.implicit_inverse.resize(nodes);
    for (std::size_t j = 0; j < nodes; ++j)
        sampled.implicit_inverse[j] = 1.0 / (1.0 - 0.25 * sampled.step * sampled.step * sampled.f_diagonal[j]);
    return sampled;
}

namespace {

// Eight lanes: lane l sums a[m] b[m] over m = l mod 8 (m below the last
// multiple of 8), the lanes are added as ((l0+l2)+(l4+l6)) + ((l1+l3)+(l5+l7)),
// then the tail in order. Both versions below keep exactly this order (and no
// fused multiply-add), so results do not depend on the machine.
double dot_sse2(const double* a, const double* b, std::size_t count) {
    using Pair = double __attribute__((vector_size(16)));
    Pair sum0{0.0, 0.0}, sum1{0.0, 0.0}, sum2{0.0, 0.0}, sum3{0.0, 0.0};
    std::size_t m = 0;
    for (; m + 8 <= count; m += 8) {
        Pair a0, a1, a2, a3, b0, b1, b2, b3;
        std::memcpy(&a0, a + m, sizeof a0);
        std::memcpy(&a1, a + m + 2, sizeof a1);
        std::memcpy(&a2, a + m + 4, sizeof a2);
        std::memcpy(&a3, a + m + 6, sizeof a3);
        std::memcpy(&b0, b + m, sizeof b0);
        std::memcpy(&b1, b + m + 2, sizeof b1);
        std::memcpy(&b2, b + m + 4, sizeof b2);
        std::memcpy(&b3, b + m + 6, sizeof b3);
        sum0 += a0 * b0;
        sum1 += a1 * b1;
        sum2 += a2 * b2;
        sum3 += a3 * b3;
    }
    const Pair total = (sum0 + sum1) + (sum2 + sum3);
    double sum = total[0] + total[1];
    for (; m < count; ++m) sum += a[m] * b[m];
    return sum;
}

#if defined(__x86_64__) && defined(__GNUC__)
#define PIDE_DOT_AVX2 1
__attribute__((target("avx2"))) double dot_avx2(const double* a, const double* b, std::size_t count) {
    using Quad = double __attribute__((vector_size(32)));
    using Pair = double __attribute__((vector_size(16)));
    Quad low{0.0, 0.0, 0.0, 0.0}, high{0.0, 0.0, 0.0, 0.0};  // lanes 0..3, 4..7
    std::size_t m = 0;
    for (; m + 8 <= count; m += 8) {
        Quad a0, a1, b0, b1;
        std::memcpy(&a0, a + m, sizeof a0);
        std::memcpy(&a1, a + m + 4, sizeof a1);
        std::memcpy(&b0, b + m, sizeof b0);
        std::memcpy(&b1, b + m + 4, sizeof b1);
        low += a0 * b0;
        high += a1 * b1;
    }
    const Pair low_pair = Pair{low[0], low[1]} + Pair{low[2], low[3]};
    const Pair high_pair = Pair{high[0], high[1]} + Pair{high[2], high[3]};
    const Pair total = low_pair + high_pair;
    double sum = total[0] + total[1];
    for (; m < count; ++m) sum += a[m] * b[m];
    return sum;
}
#endif

}  // namespace

double dot(const double* a, const double* b, std::size_t count) {
#ifdef PIDE_DOT_AVX2
    static const bool avx2 = __builtin_cpu_supports("avx2");
    if (avx2) return dot_avx2(a, b, count);
#endif
    return dot_sse2(a, b, count);
}

double dot_portable(const double* a, const double* b, std::size_t count) { return dot_sse2(a, b, count); }

}  // namespace pide::solver::detail
