// A NURBS surface prepared for ray intersection: its Bézier pieces, their grid and a BVH.
//
// Design note. Bézier clipping and seed-map Newton both work piece by piece, so the surface is
// decomposed once (kernel: Surface::DecomposeBezier), cut to the render range (SubPatch), and
// kept as a grid: piece (iu, iv) covers [breaksU[iu], breaksU[iu+1]] x [breaksV[iv], ...]. A
// parameter finds its piece by binary search, which is how a Newton step that leaves one piece
// hands over to its neighbour. A BVH over the pieces' control-hull boxes (median split on the
// longest axis) culls pieces a ray cannot hit. Everything is in the surface's object space and
// shared by every instance of the surface.
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/methods/ray_planes.h"
#include "renderer/nurbs/surface.h"

namespace nsc::render {

class PieceSet {
  public:
    struct Node {
        nurbs::Bounds3 box;
        int first = 0, count = 0;  ///< leaf: pieces order[first .. first+count)
        int right = -1;            ///< interior: left child is this+1, right child here
    };

    /// split > 1 cuts every Bézier piece into split x split equal sub-pieces (de Casteljau,
    /// exact): smaller, flatter pieces for clipping (ClipMethod).
    explicit PieceSet(const nurbs::Surface& surface, int split = 1);

    const nurbs::Surface& Surface() const { return *surface_; }
    int PieceCount() const { return int(pieces_.size()); }
    const nurbs::BezierPatch& Piece(int k) const { return pieces_[k]; }
    /// Smallest control weight of piece k: W >= it over the piece (convex hull), so a bound on
    /// |G| divided by it bounds the Euclidean distance |F| = |G| / W.
    double MinWeight(int k) const { return minWeight_[k]; }
    int PiecesU() const { return int(breaksU_.size()) - 1; }
    int PiecesV() const { return int(breaksV_.size()) - 1; }
    /// Index of the piece whose closed interval contains (u, v) (ties to the lower piece only at
    /// the far end of the range), or -1 outside the render range.
    int FindPiece(double u, double v) const;
    /// True when the surface closes on itself in u (its first and last control columns coincide
    /// and the whole domain is rendered): the sphere's and torus' seam. Newton wraps across it.
    bool ClosedU() const { return closedU_; }
    bool ClosedV() const { return closedV_; }
    const nurbs::Bounds3& Bounds() const { return bounds_; }
    double Diagonal() const { return diagonal_; }
    const std::vector<Node>& Nodes() const { return nodes_; }
    const std::vector<int>& Order() const { return order_; }

    /// Calls f(pieceIndex) for the pieces whose box the ray (o + t d, t in [tMin, *tMax]) meets,
    /// front to back roughly; f may shrink *tMax. Stops early when f returns false.
    template <typename F>
    void Traverse(const glm::dvec3& o, const glm::dvec3& d, double tMin, const double* tMax,
                  F&& f) const;

    /// Slab test; returns entry parameter or +inf. Inline: a secondary ray's walk makes about
    /// eight of these per instance it asks.
    static double BoxEntry(const nurbs::Bounds3& b, const glm::dvec3& o, const glm::dvec3& invD,
                           double tMin, double tMax) {
        double t0 = tMin, t1 = tMax;
        for (int a = 0; a < 3; ++a) {
            double tn = (b.lo[a] - o[a]) * invD[a], tf = (b.hi[a] - o[a]) * invD[a];
            if (tn > tf) std::swap(tn, tf);
            if (std::isnan(tn)) tn = -HUGE_VAL;  // 0 * inf: origin on the slab plane
            if (std::isnan(tf)) tf = HUGE_VAL;
            t0 = tn > t0 ? tn : t0;
            t1 = tf < t1 ? tf : t1;
            if (t0 > t1) return HUGE_VAL;
        }
        return t0;
    }

  private:
    int BuildNode(int first, int count, std::vector<glm::dvec3>& centres);

    const nurbs::Surface* surface_;
    std::vector<nurbs::BezierPatch> pieces_;  ///< grid order: iu + iv * PiecesU()
    std::vector<double> breaksU_, breaksV_;
    std::vector<Node> nodes_;
    std::vector<int> order_;
    std::vector<double> minWeight_;
    nurbs::Bounds3 bounds_;
    double diagonal_ = 0;
    bool closedU_ = false, closedV_ = false;
};

template <typename F>
void PieceSet::Traverse(const glm::dvec3& o, const glm::dvec3& d, double tMin, const double* tMax,
                        F&& f) const {
    if (nodes_.empty()) return;
    const glm::dvec3 invD(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
    // Each node is pushed with its box's entry parameter. Popped after *tMax has shrunk (a
    // nearer root found), the box is still crossed exactly when that entry is <= *tMax (its
    // exit was >= the entry), so the slab test is not repeated.
    struct Entry {
        int node;
        double t;
    };
    Entry stack[64];
    int top = 0;
    const double t0 = BoxEntry(nodes_[0].box, o, invD, tMin, *tMax);
    if (t0 == HUGE_VAL) return;
    stack[top++] = {0, t0};
    while (top > 0) {
        const Entry e = stack[--top];
        if (e.t > *tMax) continue;
        const Node& node = nodes_[e.node];
        if (node.right < 0) {
            for (int k = 0; k < node.count; ++k)
                if (!f(order_[node.first + k])) return;
            continue;
        }
        // Visit the nearer child first.
        const int left = e.node + 1, right = node.right;
        const double tl = BoxEntry(nodes_[left].box, o, invD, tMin, *tMax);
        const double tr = BoxEntry(nodes_[right].box, o, invD, tMin, *tMax);
        if (tl <= tr) {
            if (tr != HUGE_VAL) stack[top++] = {right, tr};
            if (tl != HUGE_VAL) stack[top++] = {left, tl};
        } else {
            if (tl != HUGE_VAL) stack[top++] = {left, tl};
            if (tr != HUGE_VAL) stack[top++] = {right, tr};
        }
    }
}

}  // namespace nsc::render
