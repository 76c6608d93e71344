// POV-Ray's text: glyph outlines (lines and quadratic Béziers, laid out by the language)
// extruded along +z from 0 to the thickness.
//
// Design note. A crossing is on a cap (z = 0 or the thickness, where the point's xy lies
// inside a glyph) or on a side wall: a line's wall is a plane strip, a quadratic's the sweep
// of the curve, where the ray's xy projection meets the curve at a root of a quadratic in the
// curve parameter. Curves are split where their y turns, so every piece is monotone in y: the
// inside test (POV-Ray's even-odd count of crossings of a ray along +x) then counts each
// piece at most once, with half-open y ranges shared exactly by neighbours. Which side of a
// piece is inside is found once, at construction, so normals point out of the solid whatever
// the contours' direction.
#pragma once

#include <memory>
#include <vector>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class TextShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Text& s);
    explicit TextShape(const scene::Text& s);
    /// POV-Ray's box: the glyph header boxes, from z = -1e-6 to the thickness + 1e-6.
    Bounds3 ObjectBounds() const override { return bounds_; }
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const override;
    bool Inside(const glm::dvec3& p) const override;

  private:
    /// P(s) = a s^2 + b s + c for s in [0, 1] (a = 0 for a line), monotone in y.
    struct Piece {
        glm::dvec2 a, b, c;
        glm::dvec2 from, to;
        double side = 1;  ///< +1 when (P'.y, -P'.x) points out of the glyph
    };
    struct Glyph {
        std::vector<Piece> pieces;
        glm::dvec2 lo, hi;  ///< the pieces' control hull (culling)
        Bounds3 box;        ///< POV-Ray's
    };
    template <class Visit>
    void Crossings(const Ray& ray, double tMin, double tMax, Visit&& visit) const;
    static bool InsideGlyph(const Glyph& g, glm::dvec2 p);

    std::vector<Glyph> glyphs_;
    double zLo_ = 0, zHi_ = 1;
    Bounds3 bounds_;
};

}  // namespace nsc::shapes
