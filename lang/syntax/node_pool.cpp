#include "lang/syntax/node_pool.h"

#include <memory>
#include <mutex>
#include <vector>

namespace nsc::lang::node_pool {
namespace {

constexpr std::size_t kChunkBytes = 64 * 1024;

// Every chunk ever made, so the memory stays reachable (and is not reported as a leak).
std::mutex chunksMutex;
std::vector<std::unique_ptr<std::max_align_t[]>>& Chunks() {
    static auto* chunks = new std::vector<std::unique_ptr<std::max_align_t[]>>();
    return *chunks;
}

}  // namespace

void* AllocateSlow(std::size_t sizeClass) {
    thread_local char* next = nullptr;
    thread_local std::size_t left = 0;
    std::size_t bytes = sizeClass * kGranule;
    if (left < bytes) {
        // Not value-initialised: nodes are constructed in place.
        std::unique_ptr<std::max_align_t[]> chunk(
            new std::max_align_t[kChunkBytes / sizeof(std::max_align_t)]);
        next = reinterpret_cast<char*>(chunk.get());
        left = kChunkBytes;
        std::lock_guard<std::mutex> lock(chunksMutex);
        Chunks().push_back(std::move(chunk));
    }
    void* p = next;
    next += bytes;
    left -= bytes;
    return p;
}

}  // namespace nsc::lang::node_pool
