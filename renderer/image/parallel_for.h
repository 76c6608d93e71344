// A fork-join loop for the image writers (sRGB encoding, PNG strips).
//
// Design note. The writers run after the render's threads are gone, so they start their own,
// a few per image. Which thread runs which index never matters: every f(i) writes only its own
// outputs, so the result is the same on any number of threads. A thread that cannot be started
// only leaves more of the work to the calling thread; f must not throw.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace nsc::image {

/// Runs f(i) for every i in [0, n) on up to `threads` threads, the caller being one of them.
template <typename F>
void ParallelFor(int n, int threads, F&& f) {
    threads = std::max(1, std::min(threads, n));
    std::atomic<int> next{0};
    auto run = [&] {
        for (int i; (i = next.fetch_add(1)) < n;) f(i);
    };
    std::vector<std::thread> pool;
    struct Join {
        std::vector<std::thread>& pool;
        ~Join() {
            for (std::thread& t : pool)
                if (t.joinable()) t.join();
        }
    } join{pool};
    try {
        pool.reserve(std::size_t(threads - 1));
        for (int t = 1; t < threads; ++t) pool.emplace_back(run);
    } catch (...) {
        // No more threads (EAGAIN, memory): the ones started and this one share the work.
    }
    run();
}

}  // namespace nsc::image
