// Rational Bézier patches: the pieces a NURBS surface decomposes into.
//
// Design note. Bézier clipping, the Martin BVH and the seed-map tessellation all work on Bézier
// patches with homogeneous control points (w*P, w), because de Casteljau subdivision and convex
// hull tests are exact in that form. A patch remembers the parameter interval it covers in the
// surface it came from, so a root found on a piece maps straight back to surface (u, v).
#pragma once

#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/nurbs/bounds.h"

namespace nsc::nurbs {

/// \brief A tensor-product rational Bézier patch over [uInterval] x [vInterval].
struct BezierPatch {
    int degreeU = 3, degreeV = 3;
    /// Homogeneous control points (w*x, w*y, w*z, w), u fastest: points[i + j*(degreeU+1)].
    std::vector<glm::dvec4> points;
    double u0 = 0, u1 = 1;       ///< the u interval this patch covers in its source surface
    double v0 = 0, v1 = 1;       ///< the v interval
    int spanU = -1, spanV = -1;  ///< index of the source knot span (decomposition), or -1

    int CountU() const { return degreeU + 1; }
    int CountV() const { return degreeV + 1; }
    const glm::dvec4& At(int i, int j) const { return points[i + j * (degreeU + 1)]; }
    glm::dvec4& At(int i, int j) { return points[i + j * (degreeU + 1)]; }
    /// Euclidean control point P(i,j) (homogeneous divided by weight).
    glm::dvec3 Euclidean(int i, int j) const;
    bool IsRational() const;

    /// Homogeneous point at surface parameters (u, v) in [u0,u1]x[v0,v1] (de Casteljau).
    glm::dvec4 EvaluateHomogeneous(double u, double v) const;
    /// Euclidean point at surface parameters (u, v).
    glm::dvec3 Evaluate(double u, double v) const;
    /// Box around the Euclidean control points (contains the patch when all weights > 0).
    Bounds3 HullBounds() const;
};

/// \brief Splits a patch at surface parameter u (u0 < u < u1) by de Casteljau, exactly.
/// lo covers [u0,u], hi covers [u,u1]; either output may alias nothing else.
void SubdivideU(const BezierPatch& patch, double u, BezierPatch* lo, BezierPatch* hi);
/// \brief Splits a patch at surface parameter v (v0 < v < v1).
void SubdivideV(const BezierPatch& patch, double v, BezierPatch* lo, BezierPatch* hi);
/// \brief The piece of a patch over [ua,ub] x [va,vb] (inside its intervals), by two splits
/// per direction.
BezierPatch SubPatch(const BezierPatch& patch, double ua, double ub, double va, double vb);

/// \brief de Casteljau on a homogeneous control polygon of degree `degree` (stride in points);
/// t is the local parameter in [0,1]. Allocation-free for degree <= kMaxDegree.
glm::dvec4 DeCasteljau(const glm::dvec4* points, int degree, int stride, double t);

}  // namespace nsc::nurbs
