// A bounding volume hierarchy over items given by their bounds (binned SAH, flattened).
//
// Design note. The BVH knows nothing of what it stores: it is built from a list of boxes and
// traversed with a callback that intersects item i. The same structure serves the top level
// (primitives) and each mesh (triangles). Nodes live in one array in depth-first order; the
// first child of an interior node follows it directly, so traversal touches memory forward.
// Build is deterministic (no threads, ties broken by index), so the tree never depends on the
// machine it was built on.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "renderer/math/ray.h"

namespace nsc::accel {

using math::Bounds3;

class Bvh {
  public:
    struct Node {
        Bounds3 bounds;
        std::uint32_t offset = 0;  ///< leaf: first item slot; interior: second child index
        std::uint16_t count = 0;   ///< items in a leaf, 0 for interior nodes
        std::uint8_t axis = 0;     ///< split axis of an interior node
    };

    Bvh() = default;
    /// Builds over items 0..bounds.size()-1. Items with empty bounds are left out.
    void Build(std::span<const Bounds3> bounds, int maxLeafItems = 4);

    bool Empty() const { return nodes_.empty(); }
    Bounds3 RootBounds() const { return nodes_.empty() ? Bounds3() : nodes_[0].bounds; }
    const std::vector<Node>& Nodes() const { return nodes_; }
    const std::vector<std::uint32_t>& Items() const { return items_; }

    /// Visits the items whose boxes the ray crosses within (tMin, *tMax), nearer boxes first.
    /// `visit(item, tMax)` returns true when it found a hit and lowered tMax; returning true
    /// from `visit` for an any-hit query (stopAtFirst) ends the traversal.
    template <typename Visit>
    bool Traverse(const math::Ray& ray, double tMin, double& tMax, Visit&& visit,
                  bool stopAtFirst = false) const {
        if (nodes_.empty()) return false;
        glm::dvec3 invDir(1.0 / ray.direction.x, 1.0 / ray.direction.y, 1.0 / ray.direction.z);
        bool negative[3] = {invDir.x < 0, invDir.y < 0, invDir.z < 0};
        std::uint32_t stack[64];
        int top = 0;
        std::uint32_t current = 0;
        bool found = false;
        for (;;) {
            const Node& node = nodes_[current];
            if (node.bounds.IntersectP(ray.origin, invDir, tMin, tMax)) {
                if (node.count > 0) {
                    for (std::uint32_t i = 0; i < node.count; ++i) {
                        if (visit(items_[node.offset + i], tMax)) {
                            found = true;
                            if (stopAtFirst) return true;
                        }
                    }
                    if (top == 0) break;
                    current = stack[--top];
                } else if (negative[node.axis]) {
                    stack[top++] = current + 1;
                    current = node.offset;
                } else {
                    stack[top++] = node.offset;
                    current = current + 1;
                }
            } else {
                if (top == 0) break;
                current = stack[--top];
            }
        }
        return found;
    }

  private:
    std::vector<Node> nodes_;
    std::vector<std::uint32_t> items_;
};

}  // namespace nsc::accel
