#include "renderer/accel/bvh.h"

#include <algorithm>
#include <numeric>

namespace nsc::accel {

namespace {

constexpr int kBins = 16;
constexpr int kMaxDepth = 60;  // the traversal stack holds 64 entries

struct BuildItem {
    Bounds3 bounds;
    glm::dvec3 centroid;
    std::uint32_t index;
};

class Builder {
  public:
    Builder(std::vector<BuildItem>& items, std::vector<Bvh::Node>& nodes,
            std::vector<std::uint32_t>& order, int maxLeaf)
        : items_(items), nodes_(nodes), order_(order), maxLeaf_(maxLeaf) {}

    void Build(size_t begin, size_t end, int depth) {
        size_t nodeIndex = nodes_.size();
        nodes_.emplace_back();
        Bounds3 bounds, centroids;
        for (size_t i = begin; i < end; ++i) {
            bounds.Extend(items_[i].bounds);
            centroids.Extend(items_[i].centroid);
        }
        nodes_[nodeIndex].bounds = bounds;
        size_t n = end - begin;
        if (n <= static_cast<size_t>(maxLeaf_) || depth >= kMaxDepth) {
            MakeLeaf(nodeIndex, begin, end);
            return;
        }
        int axis = centroids.MaxExtentAxis();
        double cmin = centroids.min[axis], cmax = centroids.max[axis];
        size_t mid;
        if (!(cmax > cmin)) {
            // All centroids coincide: split by count (items are equivalent for SAH).
            if (n <= 65535 && n <= static_cast<size_t>(maxLeaf_) * 4) {
                MakeLeaf(nodeIndex, begin, end);
                return;
            }
            mid = begin + n / 2;
        } else {
            // Binned SAH: cost of each of the kBins-1 split planes, the cheapest wins.
            Bounds3 binBounds[kBins];
            int binCount[kBins] = {};
            double scale = kBins / (cmax - cmin);
            auto binOf = [&](const BuildItem& it) {
                int b = static_cast<int>((it.centroid[axis] - cmin) * scale);
                return std::clamp(b, 0, kBins - 1);
            };
            for (size_t i = begin; i < end; ++i) {
                int b = binOf(items_[i]);
                binCount[b]++;
                binBounds[b].Extend(items_[i].bounds);
            }
            double cost[kBins - 1];
            Bounds3 acc;
            int accCount = 0;
            for (int i = 0; i < kBins - 1; ++i) {
                acc.Extend(binBounds[i]);
                accCount += binCount[i];
                cost[i] = accCount * acc.SurfaceArea();
            }
            acc = Bounds3();
            accCount = 0;
            for (int i = kBins - 1; i > 0; --i) {
                acc.Extend(binBounds[i]);
                accCount += binCount[i];
                cost[i - 1] += accCount * acc.SurfaceArea();
            }
            int best = 0;
            for (int i = 1; i < kBins - 1; ++i)
                if (cost[i] < cost[best]) best = i;
            double leafCost = static_cast<double>(n) * bounds.SurfaceArea();
            double splitCost = 0.125 * bounds.SurfaceArea() + cost[best];
            if (n <= static_cast<size_t>(maxLeaf_) * 2 && leafCost <= splitCost) {
                MakeLeaf(nodeIndex, begin, end);
                return;
            }
            auto midIt = std::partition(items_.begin() + begin, items_.begin() + end,
                                        [&](const BuildItem& it) { return binOf(it) <= best; });
            mid = static_cast<size_t>(midIt - items_.begin());
            if (mid == begin || mid == end) {
                // Degenerate partition (can happen with huge boxes): fall back to the median.
                mid = begin + n / 2;
                std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end,
                                 [&](const BuildItem& a, const BuildItem& b) {
                                     if (a.centroid[axis] != b.centroid[axis])
                                         return a.centroid[axis] < b.centroid[axis];
                                     return a.index < b.index;
                                 });
            }
        }
        nodes_[nodeIndex].axis = static_cast<std::uint8_t>(axis);
        Build(begin, mid, depth + 1);
        nodes_[nodeIndex].offset = static_cast<std::uint32_t>(nodes_.size());
        Build(mid, end, depth + 1);
    }

  private:
    void MakeLeaf(size_t nodeIndex, size_t begin, size_t end) {
        // Leaves hold at most 65535 items (the count field); larger sets are split above.
        nodes_[nodeIndex].offset = static_cast<std::uint32_t>(order_.size());
        nodes_[nodeIndex].count = static_cast<std::uint16_t>(end - begin);
        for (size_t i = begin; i < end; ++i) order_.push_back(items_[i].index);
    }

    std::vector<BuildItem>& items_;
    std::vector<Bvh::Node>& nodes_;
    std::vector<std::uint32_t>& order_;
    int maxLeaf_;
};

}  // namespace

void Bvh::Build(std::span<const Bounds3> bounds, int maxLeafItems) {
    nodes_.clear();
    items_.clear();
    std::vector<BuildItem> items;
    items.reserve(bounds.size());
    for (size_t i = 0; i < bounds.size(); ++i) {
        if (bounds[i].Empty()) continue;
        items.push_back({bounds[i], bounds[i].Centroid(), static_cast<std::uint32_t>(i)});
    }
    if (items.empty()) return;
    maxLeafItems = std::clamp(maxLeafItems, 1, 255);
    nodes_.reserve(2 * items.size());
    Builder builder(items, nodes_, items_, maxLeafItems);
    builder.Build(0, items.size(), 0);
}

}  // namespace nsc::accel
