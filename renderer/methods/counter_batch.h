// Per-thread integer counters that reach the MethodCounters map once per tile, not once per ray.
//
// Design note. std::map<std::string> updates per ray cost ~10 % of a camera ray (callgrind, the
// seed map). A method counts each ray into plain integer fields (a Tally) and either adds them
// to the map before Intersect returns (exact, the default) or, with batching, into a slot of a
// small thread-local table keyed by the method object, which FlushCounters() empties into the
// caller's per-thread map. Sums commute, so the totals do not depend on the thread count. A
// thread that meets more methods than there are slots adds the evicted slot into the map it was
// given at that moment (the caller's map for this thread, so the sums stay right).
#pragma once

#include <cstdint>
#include <string>

#include "renderer/methods/nurbs_method.h"

namespace nsc::render {

template <int N>
struct Tally {
    std::uint64_t v[N] = {};
    void Add(const Tally& o) {
        for (int i = 0; i < N; ++i) v[i] += o.v[i];
    }
};

/// Adds a tally into the map under names[i]; zero entries are skipped (no new keys for them).
template <int N>
void AddTally(const Tally<N>& t, const std::string* names, MethodCounters& counters) {
    for (int i = 0; i < N; ++i)
        if (t.v[i]) counters[names[i]] += t.v[i];
}

/// The thread-local slot table of one tally type.
template <int N>
class TallyBatch {
  public:
    /// Adds t for owner: into the map now, or into this thread's slot when batching.
    static void Record(std::uint64_t owner, bool batch, const Tally<N>& t, const std::string* names,
                       MethodCounters& counters) {
        if (!batch) {
            AddTally(t, names, counters);
            return;
        }
        Slots& s = slots_;
        for (int k = 0; k < kSlots; ++k)
            if (s.owner[k] == owner) {
                s.tally[k].Add(t);
                return;
            }
        int free = -1;
        for (int k = 0; k < kSlots && free < 0; ++k)
            if (!s.owner[k]) free = k;
        if (free < 0) {  // evict slot 0 into the current map
            AddTally(s.tally[0], s.names[0], counters);
            free = 0;
        }
        s.owner[free] = owner;
        s.names[free] = names;
        s.tally[free] = t;
    }
    /// Empties owner's slot on this thread into counters.
    static void Flush(std::uint64_t owner, MethodCounters& counters) {
        Slots& s = slots_;
        for (int k = 0; k < kSlots; ++k)
            if (s.owner[k] == owner) {
                AddTally(s.tally[k], s.names[k], counters);
                s.tally[k] = {};
                s.owner[k] = 0;
            }
    }

    /// Drops owner's slot on this thread unflushed (its destructor: counts of an object that
    /// is gone must not reach a later map by eviction).
    static void Discard(std::uint64_t owner) {
        Slots& s = slots_;
        for (int k = 0; k < kSlots; ++k)
            if (s.owner[k] == owner) s.tally[k] = {}, s.owner[k] = 0;
    }

  private:
    static constexpr int kSlots = 4;
    struct Slots {
        std::uint64_t owner[kSlots] = {};  // 0: free
        const std::string* names[kSlots] = {};
        Tally<N> tally[kSlots];
    };
    static thread_local Slots slots_;
};

template <int N>
thread_local typename TallyBatch<N>::Slots TallyBatch<N>::slots_;

}  // namespace nsc::render
