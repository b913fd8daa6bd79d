// pide/host_sim/parallel_map.hpp - independent tasks on worker threads, results in task order.
//
//     results[k] = task(k),  k = 0..count-1
//
// `workers` threads (at most count; 0 = std::thread::hardware_concurrency())
// take the next unstarted k from a shared counter, so long and short tasks
// balance; `start_order` (a permutation of 0..count-1, empty = ascending)
// says which task to start next: longest first keeps the last one short. The calling thread hands each result to in_order(k, results[k])
// for k = 0, 1, ... as soon as it and every earlier one are done (progress
// lines come out in task order whatever the finishing order). A task that
// throws stops the hand-out of new tasks; once every started task has
// finished, the tasks before the lowest failing k are handed to in_order and
// that task's exception is rethrown (so is one thrown by in_order).
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace pide::host_sim {

inline std::size_t worker_count(std::size_t requested, std::size_t count) {
    const std::size_t available = std::max<std::size_t>(1, std::thread::hardware_concurrency());
    return std::max<std::size_t>(1, std::min(requested == 0 ? available : requested, count));
}

template <class Result, class Task, class InOrder>
std::vector<Result> parallel_map(std::size_t count, std::size_t workers, Task task, InOrder in_order,
                                 const std::vector<std::size_t>& start_order = {}) {
    std::vector<std::optional<Result>> slots(count);
    std::vector<std::exception_ptr> failures(count);
    std::vector<char> done(count, 0);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;
    std::condition_variable finished;

    auto work = [&] {
        for (;;) {
            if (stop.load()) return;
            const std::size_t started = next.fetch_add(1);
            if (started >= count) return;
            const std::size_t k = start_order.empty() ? started : start_order[started];
            std::optional<Result> result;
            std::exception_ptr failure;
            try {
                result.emplace(task(k));
            } catch (...) {
                failure = std::current_exception();
                stop.store(true);
            }
            {
                const std::lock_guard<std::mutex> lock(mutex);
                slots[k] = std::move(result);
                failures[k] = failure;
                done[k] = 1;
            }
            finished.notify_all();
        }
    };
    std::vector<std::thread> threads;
    const std::size_t thread_count = worker_count(workers, count);
    for (std::size_t t = 0; t < thread_count; ++t) threads.emplace_back(work);
    struct Joiner {
        std::vector<std::thread>& threads;
        ~Joiner() {
            for (std::thread& thread : threads) thread.join();
        }
    } joiner{threads};

    // Hands out results in order; returns the failure that ends the hand-out (or none).
    std::size_t k = 0;
    auto hand_out = [&](bool wait) -> std::exception_ptr {
        for (; k < count; ++k) {
            std::unique_lock<std::mutex> lock(mutex);
            if (wait) finished.wait(lock, [&] { return done[k] != 0 || stop.load(); });
            if (done[k] == 0) return nullptr;
            if (failures[k]) return failures[k];
            lock.unlock();
            try {
                in_order(k, *slots[k]);
            } catch (...) {
                stop.store(true);
                return std::current_exception();
            }
        }
        return nullptr;
    };
    std::exception_ptr failure = hand_out(true);
    if (k < count) {
        // Stopped: let the started tasks finish, report those before the first failure.
        for (std::thread& thread : threads) thread.join();
        threads.clear();
        if (!failure) failure = hand_out(false);
        for (std::size_t m = k; m < count && !failure; ++m) failure = failures[m];
        if (failure) std::rethrow_exception(failure);
    }
    std::vector<Result> results;
    results.reserve(count);
    for (std::optional<Result>& slot : slots) results.push_back(std::move(*slot));
    return results;
}

}  // namespace pide::host_sim
