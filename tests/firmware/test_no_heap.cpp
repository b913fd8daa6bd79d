// No heap use in step(): a counting global operator new for this executable.
#include <doctest/doctest.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

#include "gains_no_heap.hpp"
#include "law_fixtures.hpp"
#include "pide/controller.hpp"
#include "pide/runtime_controller.hpp"

namespace {
std::atomic<std::size_t> g_allocations{0};
// Out of line so that the compiler does not pair the inlined free() with new.
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t size) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }

TEST_CASE("the counting operator new sees allocations") {
    const std::size_t before = g_allocations.load();
    std::vector<int> v(10);
    CHECK(g_allocations.load() > before);
}

// data/gains_no_heap.conf: the run-time case below has the same sensors and period.
static_assert(gains_no_heap::sensor_count == 21 && gains_no_heap::period_s == 0.01);
static_assert(gains_no_heap::reconstruction_factor > 1 && gains_no_heap::output_filter_tau_s > 0.0 &&
              gains_no_heap::saturation_enabled);

TEST_CASE("no heap allocation in Controller and RuntimeController steps") {
    static pide::Controller<gains_no_heap::Gains> fixed;
    fixtures::Case c;
    c.sensors = 21;
    c.reconstruct = true;
    c.period_s = 0.01;
    pide::RuntimeController<double> runtime(fixtures::parameters(c));
    std::array<float, 21> s{};
    std::array<double, 21> d{};
    const std::size_t before = g_allocations.load();
    for (std::size_t k = 0; k < 500; ++k) {
        for (std::size_t j = 0; j < 21; ++j) {
            d[j] = fixtures::sample(j, 21, k, 0.01);
            s[j] = static_cast<float>(d[j]);
        }
        if (k % 50 == 7) {
            s[3] = std::numeric_limits<float>::quiet_NaN();
            d[20] = std::numeric_limits<double>::quiet_NaN();
        }
        (void)fixed.step(s);
        (void)runtime.step(d.data());
    }
    fixed.reset();
    runtime.reset();
    CHECK(g_allocations.load() == before);
}
