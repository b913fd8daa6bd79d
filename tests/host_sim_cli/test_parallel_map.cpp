// pide::host_sim::parallel_map: results in task order whatever the finishing order,
// in_order called in order, every task run once, the first failure rethrown.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "pide/host_sim/parallel_map.hpp"

TEST_CASE("parallel_map returns results and reports them in task order") {
    for (const std::size_t workers : {1, 2, 3, 0}) {
        CAPTURE(workers);
        std::atomic<int> calls{0};
        std::vector<std::size_t> reported;
        // Early tasks sleep longest, so later ones finish first on several workers.
        const auto results = pide::host_sim::parallel_map<std::size_t>(
            7, workers,
            [&](std::size_t k) {
                ++calls;
                std::this_thread::sleep_for(std::chrono::milliseconds(2 * (7 - k)));
                return k * k;
            },
            [&](std::size_t k, const std::size_t& value) {
                CHECK(value == k * k);
                reported.push_back(k);
            });
        CHECK(calls.load() == 7);
        REQUIRE(results.size() == 7);
        for (std::size_t k = 0; k < 7; ++k) {
            CHECK(results[k] == k * k);
            CHECK(reported[k] == k);
        }
    }
    CHECK(pide::host_sim::parallel_map<int>(
              0, 2, [](std::size_t) { return 1; }, [](std::size_t, const int&) {})
              .empty());
}

TEST_CASE("parallel_map starts tasks in the given order and still returns them in task order") {
    std::vector<std::size_t> started;
    const std::vector<std::size_t> order{3, 0, 2, 1};
    const auto results = pide::host_sim::parallel_map<std::size_t>(
        4, 1,
        [&](std::size_t k) {
            started.push_back(k);
            return k + 10;
        },
        [](std::size_t, const std::size_t&) {}, order);
    CHECK(started == order);
    CHECK(results == std::vector<std::size_t>{10, 11, 12, 13});
}

TEST_CASE("parallel_map rethrows the failure of the lowest task and reports only the tasks before it") {
    std::vector<std::size_t> reported;
    auto task = [](std::size_t k) -> int {
        if (k == 3) throw std::runtime_error("task 3");
        if (k == 5) throw std::logic_error("task 5");
        return static_cast<int>(k);
    };
    CHECK_THROWS_WITH_AS(
        pide::host_sim::parallel_map<int>(8, 1, task, [&](std::size_t k, const int&) { reported.push_back(k); }),
        "task 3", std::runtime_error);
    CHECK(reported == std::vector<std::size_t>{0, 1, 2});
    reported.clear();
    CHECK_THROWS_AS(
        pide::host_sim::parallel_map<int>(8, 2, task, [&](std::size_t k, const int&) { reported.push_back(k); }),
        std::runtime_error);
    CHECK(reported.size() <= 3);
}
