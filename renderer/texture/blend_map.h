// POV-Ray's blend-map search, shared by colour, pigment and texture maps.
#pragma once

#include <cstddef>
#include <span>

namespace nsc::texture {

/// \brief The two entries around a value and their weights: `prev == cur` is one entry alone
/// (weight 1); otherwise the mix is prevWeight * prev + curWeight * cur.
struct BlendPick {
    std::size_t prev = 0, cur = 0;
    double prevWeight = 0.0, curWeight = 1.0;
};

/// As POV-Ray's BlendMap::Search: below the first entry the first, from the last on the last,
/// between two entries both by the fraction of the way (two equal values make a step; a value
/// equal to an entry's takes the first such entry). Entries are read in the order given, their
/// values in single precision as POV-Ray stores them. `map` must not be empty.
template <class Entry>
BlendPick SearchBlendMap(std::span<const Entry> map, double value) {
    auto at = [&map](std::size_t i) {
        return static_cast<double>(static_cast<float>(map[i].value));
    };
    const std::size_t last = map.size() - 1;
    BlendPick pick;
    if (value >= at(last)) {
        pick.prev = pick.cur = last;
    } else {
        while (value > at(pick.cur)) pick.prev = pick.cur++;
    }
    if (value == at(pick.cur)) pick.prev = pick.cur;
    if (pick.prev != pick.cur) {
        pick.curWeight = (value - at(pick.prev)) / (at(pick.cur) - at(pick.prev));
        pick.prevWeight = 1.0 - pick.curWeight;
    }
    return pick;
}

}  // namespace nsc::texture
