// The trimmed region of a NURBS patch: which (u, v) a trimmed_by patch renders.
//
// Design note. A point is inside when a ray from it towards +u crosses the loops an odd number
// of times (even-odd: orientation does not matter, outer loops and holes need no marking). The
// decision is exact up to round-off: each curve is decomposed into rational Bézier segments
// (A5.7 for curves), cut into pieces whose control polygons are monotone in v (so the piece
// crosses each horizontal line at most once: rational Bézier curves with positive weights are
// variation diminishing), and a query against a piece subdivides it by de Casteljau until its
// control box lies wholly left or right of the point, bounded at kMaxDepth halvings. Order-2
// curves (polylines) skip the subdivision: each span is a segment. Pieces span [v0, v1) half
// open, so a vertex shared by two pieces is counted once. The per-patch acceleration is a grid
// of horizontal bands, each listing the pieces whose v-range meets it.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/scene/description.h"

namespace nsc::nurbs {

class Trim {
  public:
    /// Subdivisions of one piece before the point is compared with the chord of its last box
    /// (2^-60 of the piece's parameter interval: far below double precision of the point).
    static constexpr int kMaxDepth = 60;

    /// From the loops of a patch (each loop closed; gaps between curves are bridged by
    /// segments, so a loop is closed exactly whatever the data's round-off).
    explicit Trim(const std::vector<scene::NurbsPatch::TrimLoop>& loops);

    bool Empty() const { return pieces_.empty(); }
    /// True when (u, v) is inside the trimmed region.
    bool Inside(double u, double v) const;
    /// Crossings of the ray from (u, v) towards +u with the loops.
    int Crossings(double u, double v) const;

    /// True when the box [lo, hi] lies wholly outside the region: no piece's control box meets
    /// it (so no loop passes through it) and its centre is outside.
    bool BoxOutside(glm::dvec2 lo, glm::dvec2 hi) const;

    /// The box of all loops (no point outside it is inside the region).
    glm::dvec2 Lo() const { return lo_; }
    glm::dvec2 Hi() const { return hi_; }
    std::size_t PieceCount() const { return pieces_.size(); }

  private:
    /// A v-monotone rational Bézier piece, homogeneous points (w·u, w·v, w); degree 1 is a segment.
    struct Piece {
        int degree = 1;
        int first = 0;  ///< index of its first point in points_
        double vLo = 0, vHi = 0, uLo = 0, uHi = 0;
    };
    void AddCurve(const scene::NurbsPatch::TrimCurve& curve);
    void AddBezier(const glm::dvec3* p, int degree, int depth);
    void AddSegment(glm::dvec2 a, glm::dvec2 b);
    bool PieceCrosses(const Piece& piece, double u, double v) const;

    std::vector<Piece> pieces_;
    std::vector<glm::dvec3> points_;
    /// Boxes (u0, v0, u1, v1) of the loops' parts flat in v: never crossed, but BoxOutside
    /// must see them.
    std::vector<glm::dvec4> flat_;
    glm::dvec2 lo_{0}, hi_{0};
    // Bands of equal height over [lo_.y, hi_.y]: band b lists pieces bandStart_[b] ..
    // bandStart_[b + 1] - 1 of bandPieces_.
    int bands_ = 0;
    double bandScale_ = 0;
    std::vector<int> bandStart_, bandPieces_;
};

}  // namespace nsc::nurbs
