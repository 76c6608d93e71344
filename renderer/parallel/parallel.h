// The renderer's one way of starting threads: the tracing workers, the builds that run side by
// side, and the image writers all go through these three helpers.
//
// Design note. Every caller arranges its work so that which thread runs what never changes a
// result (each piece writes only its own outputs), so a thread that cannot be started (EAGAIN,
// memory) only leaves more of the work to the threads that did start. The helpers never throw
// for want of a thread, and they join every thread they started before returning or unwinding.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <utility>
#include <vector>

namespace nsc::parallel {

namespace detail {

// Joins what it holds when it goes out of scope, whatever unwinds through it.
struct JoinAll {
    std::vector<std::thread>& pool;
    ~JoinAll() {
        for (std::thread& t : pool)
            if (t.joinable()) t.join();
    }
};

}  // namespace detail

/// Runs worker(id) for id in [1, count) on new threads and then, on the calling thread,
/// beforeOwnWork() followed by worker(0). Workers share their work through state of their own
/// (a job counter), so those that could not be started are simply missing. Neither function
/// may throw: a worker records its error for the caller.
template <typename Worker, typename Before>
void RunWorkers(int count, Worker&& worker, Before&& beforeOwnWork) {
    std::vector<std::thread> pool;
    detail::JoinAll join{pool};
    try {
        pool.reserve(static_cast<std::size_t>(std::max(0, count - 1)));
        for (int id = 1; id < count; ++id) pool.emplace_back([&worker, id] { worker(id); });
    } catch (...) {
        // No more threads: those started and this one share the work.
    }
    beforeOwnWork();
    worker(0);
}

/// Runs f(i) for every i in [0, n) on up to `threads` threads, the caller being one of them.
/// f must not throw.
template <typename F>
void ParallelFor(int n, int threads, F&& f) {
    std::atomic<int> next{0};
    auto run = [&](int) {
        for (int i; (i = next.fetch_add(1)) < n;) f(i);
    };
    RunWorkers(std::max(1, std::min(threads, n)), run, [] {});
}

/// Runs `side` on a second thread while the caller runs `main`, when `concurrently` and a
/// thread can be had; otherwise `side` first, then `main`. Returns after both; an exception of
/// either is rethrown here (main's first), never while the other is still running.
template <typename Side, typename Main>
void RunBeside(bool concurrently, Side&& side, Main&& main) {
    std::exception_ptr sideError;
    auto runSide = [&] {
        try {
            side();
        } catch (...) {
            sideError = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    {
        detail::JoinAll join{pool};
        if (concurrently) {
            try {
                pool.emplace_back(runSide);
            } catch (...) {
                // No second thread: one after the other.
            }
        }
        if (pool.empty()) runSide();
        main();  // if main throws, `join` waits for side before the exception leaves
    }
    if (sideError) std::rethrow_exception(sideError);
}

}  // namespace nsc::parallel
