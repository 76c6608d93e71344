// The NURBS surface: the one geometry kernel every intersection method uses.
//
// Design note. A Surface owns a validated tensor-product NURBS: orders, knot vectors and
// homogeneous control points (w*P, w) in double precision, stored u fastest. Everything a method
// needs is here: the homogeneous form Sw = (X, Y, Z, W) and its partials (Newton on
// G_k = N_k·(X,Y,Z) + d_k·W needs no quotient rule), Euclidean points with first and second
// derivatives (A3.6 + Eq. 4.20), normals that stay defined at poles and collapsed edges, hull
// bounds, knot insertion and refinement (A5.1, A5.4), and Bézier decomposition (A5.7). Evaluation
// never allocates: it works in fixed-size stack arrays (degree <= kMaxDegree). Tessellation lives
// in tessellate.h, Bézier pieces in bezier.h; this header includes both for convenience.
//
// Parameters outside the knots' valid interval are clamped into it. The render range
// (URange/VRange) is a sub-rectangle of the domain (UDomain/VDomain); methods report hits only
// inside the render range.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/nurbs/basis.h"
#include "renderer/nurbs/bezier.h"
#include "renderer/nurbs/bounds.h"
#include "renderer/nurbs/trim.h"
#include "renderer/scene/description.h"

namespace nsc::nurbs {

/// \brief Euclidean point and partial derivatives; unrequested orders stay zero.
struct SurfaceDerivs {
    glm::dvec3 S{0}, Su{0}, Sv{0};
    glm::dvec3 Suu{0}, Suv{0}, Svv{0};
};

/// \brief Homogeneous point (X, Y, Z, W) and partials; unrequested orders stay zero.
struct HomogeneousDerivs {
    glm::dvec4 S{0}, Su{0}, Sv{0};
    glm::dvec4 Suu{0}, Suv{0}, Svv{0};
};

class Surface {
  public:
    Surface() = default;  ///< an empty surface (Valid() is false); assign before use

    /// From the scene description (Euclidean points with weights in .w). Throws
    /// std::invalid_argument with a message naming the field when the data is invalid.
    explicit Surface(const scene::NurbsPatch& patch);

    /// From raw data: points are Euclidean with the weight in .w (not premultiplied), u fastest.
    /// Empty knot vectors mean clamped uniform on [0,1]. A range with lo >= hi means the whole
    /// domain. Throws std::invalid_argument on invalid data.
    Surface(int orderU, int orderV, int countU, int countV, std::vector<double> knotsU,
            std::vector<double> knotsV, std::span<const glm::dvec4> points,
            glm::dvec2 uRange = {0, 0}, glm::dvec2 vRange = {0, 0});

    /// From a Bézier patch (clamped knots on its u/v intervals, homogeneous points copied).
    static Surface FromBezier(const BezierPatch& patch);

    /// Checks raw data; returns an empty string when valid, otherwise a message that names the
    /// field and the expected value (the same text the constructors throw).
    static std::string Check(int orderU, int orderV, int countU, int countV,
                             std::span<const double> knotsU, std::span<const double> knotsV,
                             std::span<const glm::dvec4> points, glm::dvec2 uRange,
                             glm::dvec2 vRange);

    bool Valid() const { return countU_ > 0; }

    // ---- data ----
    int OrderU() const { return orderU_; }
    int OrderV() const { return orderV_; }
    int DegreeU() const { return orderU_ - 1; }
    int DegreeV() const { return orderV_ - 1; }
    int CountU() const { return countU_; }
    int CountV() const { return countV_; }
    const std::vector<double>& KnotsU() const { return knotsU_; }
    const std::vector<double>& KnotsV() const { return knotsV_; }
    /// Homogeneous control points (w*P, w), u fastest: [i + j*CountU()].
    const std::vector<glm::dvec4>& HomogeneousPoints() const { return cw_; }
    const glm::dvec4& ControlPointW(int i, int j) const { return cw_[i + j * countU_]; }
    glm::dvec3 ControlPoint(int i, int j) const;  ///< Euclidean
    double Weight(int i, int j) const { return cw_[i + j * countU_].w; }
    bool IsRational() const { return rational_; }

    /// The knots' valid interval [U[p], U[n+1]] (and V).
    glm::dvec2 UDomain() const { return {knotsU_[orderU_ - 1], knotsU_[countU_]}; }
    glm::dvec2 VDomain() const { return {knotsV_[orderV_ - 1], knotsV_[countV_]}; }
    /// The part of the domain that is rendered.
    glm::dvec2 URange() const { return uRange_; }
    glm::dvec2 VRange() const { return vRange_; }
    void SetRange(glm::dvec2 uRange, glm::dvec2 vRange);  ///< clamped into the domain

    /// Distinct knot values inside the domain, ends included: span boundaries
    /// (breaks[0] = domain lo, breaks.back() = domain hi).
    std::vector<double> BreaksU() const;
    std::vector<double> BreaksV() const;

    // ---- trimming ----
    /// The trim loops of the patch it was made from (trim.h); null for an untrimmed surface.
    /// Knot operations keep it (they keep the parameters); FromBezier and the raw constructor
    /// give none.
    const Trim* TrimRegion() const { return trim_.get(); }
    /// True when (u, v) is rendered: inside the trimmed region, or the surface has no trim.
    bool InTrim(double u, double v) const { return !trim_ || trim_->Inside(u, v); }

    // ---- evaluation (allocation-free) ----
    int FindSpanU(double u) const;
    int FindSpanV(double v) const;
    glm::dvec4 EvaluateHomogeneous(double u, double v) const;
    /// Homogeneous point and partials up to `order` (0, 1 or 2).
    HomogeneousDerivs EvaluateHomogeneousDerivs(double u, double v, int order = 1) const;
    glm::dvec3 Evaluate(double u, double v) const;
    /// Euclidean point and partials up to `order` (0, 1 or 2), by Eq. 4.20.
    SurfaceDerivs EvaluateDerivs(double u, double v, int order = 1) const;
    /// Unit normal Su x Sv. Where that vanishes (poles, collapsed edges) the limit direction
    /// from inside the domain: Suv x Sv or Su x Suv, else a nearby interior evaluation.
    glm::dvec3 Normal(double u, double v) const;
    /// Normal from already-computed derivatives at (u, v); where first order is degenerate and
    /// no second derivatives were given, they are evaluated.
    glm::dvec3 NormalFromDerivs(const SurfaceDerivs& d, double u, double v) const;

    // ---- bounds ----
    /// Box around all Euclidean control points (contains the surface: weights are > 0).
    Bounds3 HullBounds() const;

    // ---- knot operations (exact; the surface is unchanged) ----
    /// A5.1: insert knot u `times` times (total multiplicity capped at the degree).
    Surface InsertKnotU(double u, int times = 1) const;
    Surface InsertKnotV(double v, int times = 1) const;
    /// A5.4: insert every value of X (sorted, inside the domain) once.
    Surface RefineKnotsU(std::span<const double> X) const;
    Surface RefineKnotsV(std::span<const double> X) const;
    /// A5.7 in both directions: one Bézier patch per non-empty span pair, v-major
    /// (patch index = spanIndexU + spanIndexV * spanCountU), intervals and span indices set.
    std::vector<BezierPatch> DecomposeBezier() const;

  private:
    void Init(int orderU, int orderV, int countU, int countV, std::vector<double> knotsU,
              std::vector<double> knotsV, std::span<const glm::dvec4> euclidean, glm::dvec2 uRange,
              glm::dvec2 vRange);
    void UpdateDerived();
    double ClampU(double u) const;
    double ClampV(double v) const;

    int orderU_ = 0, orderV_ = 0, countU_ = 0, countV_ = 0;
    std::vector<double> knotsU_, knotsV_;
    std::vector<glm::dvec4> cw_;
    glm::dvec2 uRange_{0, 1}, vRange_{0, 1};
    bool rational_ = false;
    std::shared_ptr<const Trim> trim_;
    double hullDiagonal_ = 1;  ///< length of the hull box diagonal: the scale of the surface
};

}  // namespace nsc::nurbs

#include "renderer/nurbs/tessellate.h"
