// A pooled allocator for syntax-tree nodes (Expr, Item).
//
// Design note. A 1 MB scene makes a few hundred thousand small nodes, each with its own
// `new`; general-purpose malloc/free of them was the largest single cost of parsing (and of
// tearing the tree down). Nodes are carved from 64 KiB chunks, and a freed node goes on a
// free list of its size class to be reused by the next parse, the way arena allocators in
// compilers work, while keeping the tree's ownership model (unique_ptr) unchanged.
// Free lists are per thread (no locking on the hot path); a node freed on another thread simply
// joins that thread's list. Chunks are never returned: they stay reachable from a global list.
// Under AddressSanitizer the pool is bypassed so the sanitizer still checks node lifetimes.
#pragma once

#include <cstddef>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define NSC_NODE_POOL 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NSC_NODE_POOL 0
#endif
#endif
#ifndef NSC_NODE_POOL
#define NSC_NODE_POOL 1
#endif

namespace nsc::lang::node_pool {

constexpr std::size_t kGranule = 16;
constexpr std::size_t kMaxPooled = 512;  ///< larger requests go to operator new

void* AllocateSlow(std::size_t sizeClass);

struct FreeNode {
    FreeNode* next;
};

/// Per-thread free lists, one per size class of kGranule bytes.
inline FreeNode*& FreeList(std::size_t sizeClass) {
    thread_local FreeNode* lists[kMaxPooled / kGranule + 1] = {};
    return lists[sizeClass];
}

inline void* Allocate(std::size_t n) {
#if NSC_NODE_POOL
    if (n <= kMaxPooled) {
        std::size_t c = (n + kGranule - 1) / kGranule;
        FreeNode*& head = FreeList(c);
        if (head) {
            FreeNode* p = head;
            head = p->next;
            return p;
        }
        return AllocateSlow(c);
    }
#endif
    return ::operator new(n);
}

inline void Free(void* p, std::size_t n) noexcept {
#if NSC_NODE_POOL
    if (n <= kMaxPooled) {
        std::size_t c = (n + kGranule - 1) / kGranule;
        auto* node = static_cast<FreeNode*>(p);
        node->next = FreeList(c);
        FreeList(c) = node;
        return;
    }
#endif
    ::operator delete(p);
}

}  // namespace nsc::lang::node_pool

/// Gives a node type the pooled operator new/delete.
#define NSC_POOLED_NODE                                            \
    static void* operator new(std::size_t n) {                     \
        return ::nsc::lang::node_pool::Allocate(n);                \
    }                                                              \
    static void operator delete(void* p, std::size_t n) noexcept { \
        ::nsc::lang::node_pool::Free(p, n);                        \
    }
