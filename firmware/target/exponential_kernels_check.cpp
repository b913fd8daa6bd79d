// The assembly mode kernels (pide/exponential_mode_kernels.hpp) against the
// portable mode steps of pide/exponential_history.hpp, on the target: two
// copies of the same tables and ring, one stepped with the kernels and one with
// exponential_step<float, false>, must give bit-identical sums at every step
// and bit-identical state words at the end. This file is compiled without
// floating-point contraction, so the portable steps round as the host's do.
//
// Segments: block lengths 20, 40, 30, 20, 4, 10 and 10 with 11, 2, 12, 1, 5,
// 2 and 2 whole blocks (every block position, Horner term and rebuild is
// visited; e = 1, n = 1 and a Horner term at the block start among them), real
// poles and pairs up to |z| = 1.02 per step, one segment of a pair alone and
// one of a real pole alone (a kernel with no mode to run); the ring gets a random walk with level
// steps, spikes of 1e30 and spikes of the largest float, whose overflow (inf,
// then NaN in the products) the selects must drop the same way (a NaN matches
// any NaN). The direct taps' blocks (lags 0, 2 and 396, whose block reads the
// ring's mirror; their own assembly loop) are checked bit for bit against the
// dot kernel's block by block, and against their plain sum. Prints PASS, or
// FAIL and the first difference (exit 3).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>

#include "direct_blocks.hpp"
#include "pide/exponential_history.hpp"
#include "pide/history_ring.hpp"

#if !PIDE_EXPONENTIAL_MODES_IN_ASM
#error "this check is for a target with the assembly kernels"
#endif

namespace {

constexpr std::size_t kSlots = 400;
// n = 11, 2, 12 whole blocks; e = 1 (the rebuild at the block start); n = 1 (no Horner term); n - 1 = B
// (a Horner term at every position, the block start included).
constexpr pide::ExponentialSegment kSegments[] = {{1, 233, 20, 2, 2}, {3, 97, 40, 1, 1}, {0, 361, 30, 2, 3},
                                                  {5, 35, 20, 1, 1},  {7, 22, 4, 1, 1},  {9, 30, 10, 0, 1},
                                                  {11, 30, 10, 1, 0}};
constexpr pide::RealMode<float> kReal[] = {
    pide::make_real_mode<float>(1.013, 0.7e-3, kSegments[0]), pide::make_real_mode<float>(0.985, -0.2e-3, kSegments[0]),
    pide::make_real_mode<float>(1.0, 1.1e-3, kSegments[1]),   pide::make_real_mode<float>(1.02, 3e-6, kSegments[2]),
    pide::make_real_mode<float>(0.9, 0.5e-3, kSegments[2]),   pide::make_real_mode<float>(1.01, 2e-4, kSegments[3]),
    pide::make_real_mode<float>(0.97, -3e-4, kSegments[4]),   pide::make_real_mode<float>(1.005, 2e-4, kSegments[6])};
constexpr pide::PairMode<float> kPairs[] = {
    pide::make_pair_mode<float>({1.0159, 0.0041}, {1e-5, -2e-5}, kSegments[0]),
    pide::make_pair_mode<float>({0.9949, 0.0519}, {0.2e-3, 0.1e-3}, kSegments[0]),
    pide::make_pair_mode<float>({1.0019, 0.0161}, {3e-4, 1e-4}, kSegments[1]),
    pide::make_pair_mode<float>({0.9978, 0.0200}, {-0.3e-3, 0.2e-3}, kSegments[2]),
    pide::make_pair_mode<float>({1.0099, 0.0050}, {1e-6, 1e-6}, kSegments[2]),
    pide::make_pair_mode<float>({0.9900, 0.1300}, {0.05e-3, 0.02e-3}, kSegments[2]),
    pide::make_pair_mode<float>({1.0120, 0.0300}, {1e-4, -2e-4}, kSegments[3]),
    pide::make_pair_mode<float>({0.9500, 0.2000}, {2e-4, 1e-4}, kSegments[4]),
    pide::make_pair_mode<float>({1.0050, 0.0400}, {1e-4, 1e-4}, kSegments[5])};
constexpr std::uint32_t kDirectLags[] = {0, 2, 396};
constexpr float kDirect[] = {0.4e-3f, -1.1e-3f, 0.2e-3f};
constexpr auto kBlocks = direct_blocks<direct_block_count(kDirectLags)>(kDirectLags, kDirect);
constexpr pide::ExponentialTables<float> kTables = exponential_tables(kSegments, kReal, kPairs, kBlocks);
constexpr std::size_t kStateWords = pide::exponential_state_words(kSegments, std::size(kSegments));

float g_kernel_state[kStateWords], g_portable_state[kStateWords];
std::uint32_t g_kernel_phases[std::size(kSegments) * pide::kSegmentPhaseWords];
std::uint32_t g_portable_phases[std::size(kSegments) * pide::kSegmentPhaseWords];
float g_ring[pide::ring_storage_words(kSlots)];

std::uint32_t bits(float x) {
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}
/// The same bits, or both NaN (which operand's payload a NaN carries is not part of the contract).
bool same(float a, float b) { return bits(a) == bits(b) || (a != a && b != b); }

}  // namespace

int main() {
    const pide::ExponentialBuffers<float> kernel{g_kernel_state, g_kernel_phases};
    const pide::ExponentialBuffers<float> portable{g_portable_state, g_portable_phases};
    pide::exponential_reset(kTables, kernel);
    pide::exponential_reset(kTables, portable);
    std::size_t head = 0;
    float walk = 0.0f, level = 0.0f;
    constexpr std::size_t kSteps = 6000;
    for (std::size_t k = 0; k < kSteps; ++k) {
        const std::uint32_t hash = static_cast<std::uint32_t>(k) * 2654435761u;
        walk = 0.999f * walk + 0.01f * static_cast<float>(static_cast<int>(hash >> 28) - 8);
        if (k % 173 == 0) level = static_cast<float>(static_cast<int>((hash >> 20) & 15u) - 7);
        head = pide::ring_previous_slot(head, kSlots);
        // Spikes of 1e30 and of the largest float (whose sums overflow to inf, then NaN).
        g_ring[head] = k % 1999 == 11 ? 1e30f : k % 2333 == 1500 ? 3.4028235e38f : walk + level;
        pide::ring_refresh_mirror(g_ring, kSlots);
        // The direct taps' blocks (their own assembly loop) against the plain sum, in double.
        double direct = 0.0, magnitude = 0.0;
        for (std::size_t d = 0; d < std::size(kDirectLags); ++d) {
            const double term =
                static_cast<double>(kDirect[d]) * static_cast<double>(g_ring[(head + kDirectLags[d]) % kSlots]);
            direct += term;
            magnitude += term < 0.0 ? -term : term;
        }
        const float direct_kernel = pide::detail::direct_sum(kTables, g_ring, kSlots, head);
        const float direct_blocks = pide::detail::direct_sum<float>(kTables, g_ring, kSlots, head);
        if (!same(direct_kernel, direct_blocks)) {
            std::printf("FAIL: step %u: direct taps %.9g, block by block %.9g\n", static_cast<unsigned>(k),
                        static_cast<double>(direct_kernel), static_cast<double>(direct_blocks));
            return 3;
        }
        const double direct_error = static_cast<double>(direct_kernel) - direct;
        if (!(direct_error <= 1e-6 * magnitude && -direct_error <= 1e-6 * magnitude) && magnitude < 1e30) {
            std::printf("FAIL: step %u: direct taps %.9g, plain sum %.9g\n", static_cast<unsigned>(k),
                        static_cast<double>(direct + direct_error), direct);
            return 3;
        }
        const float a = pide::exponential_step<float, true>(kTables, kernel, g_ring, kSlots, head);
        const float b = pide::exponential_step<float, false>(kTables, portable, g_ring, kSlots, head);
        if (!same(a, b)) {
            std::printf("FAIL: step %u: kernels %.9g, portable %.9g\n", static_cast<unsigned>(k),
                        static_cast<double>(a), static_cast<double>(b));
            return 3;
        }
    }
    for (std::size_t i = 0; i < kStateWords; ++i)
        if (!same(g_kernel_state[i], g_portable_state[i])) {
            std::printf("FAIL: state word %u: kernels %.9g, portable %.9g\n", static_cast<unsigned>(i),
                        static_cast<double>(g_kernel_state[i]), static_cast<double>(g_portable_state[i]));
            return 3;
        }
    std::printf("kernel_check_steps = %u\n", static_cast<unsigned>(kSteps));
    std::printf("PASS\n");
    return 0;
}
