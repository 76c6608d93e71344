// A ray as the intersection of two planes, and Bézier pieces projected onto them.
//
// Design note. Both NURBS methods here solve G_k(u,v) = N_k·(X,Y,Z) + d_k·W = 0 (method.md §2) on
// rational Bézier pieces. Projecting a piece's homogeneous control points onto the two planes
// gives a 2D polynomial net g_ij = (N1·P̃_ij + d1·w_ij, N2·P̃_ij + d2·w_ij): Bézier clipping
// needs exactly that net (its convex hull bounds G), and Newton–Cramer then evaluates only two
// components instead of four. Evaluating this net is Bernstein summation of already-projected
// coefficients, specific to these methods; the kernel (renderer/nurbs/) stays the one evaluator
// of surfaces and is what the tests check this against. Allocation-free; degree <= kMaxDegree.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/nurbs/basis.h"
#include "renderer/nurbs/bezier.h"

namespace nsc::render {

/// \brief The planes N1·x + d1 = 0 and N2·x + d2 = 0 whose intersection is the ray; N1, N2 and
/// the stored direction are unit, so G_k / W is the Euclidean distance from plane k.
struct RayPlanes {
    glm::dvec3 origin{0}, direction{0, 0, 1};  ///< direction: the ray's, unnormalised
    glm::dvec3 n1{1, 0, 0}, n2{0, 1, 0};
    double d1 = 0, d2 = 0;
    double invDirLength2 = 1;  ///< 1 / (direction·direction)

    RayPlanes() = default;
    RayPlanes(const glm::dvec3& o, const glm::dvec3& d) : origin(o), direction(d) {
        double len2 = glm::dot(d, d);
        invDirLength2 = len2 > 0 ? 1.0 / len2 : 0.0;
        glm::dvec3 u = len2 > 0 ? d / std::sqrt(len2) : glm::dvec3(0, 0, 1);
        glm::dvec3 a = glm::abs(u);
        n1 = (a.x > a.y && a.x > a.z) ? glm::dvec3(u.y, -u.x, 0) : glm::dvec3(0, u.z, -u.y);
        n1 = glm::normalize(n1);
        n2 = glm::normalize(glm::cross(n1, u));
        d1 = -glm::dot(n1, o);
        d2 = -glm::dot(n2, o);
    }
    /// (G1, G2) of one homogeneous point.
    glm::dvec2 Project(const glm::dvec4& p) const {
        return {n1.x * p.x + n1.y * p.y + n1.z * p.z + d1 * p.w,
                n2.x * p.x + n2.y * p.y + n2.z * p.z + d2 * p.w};
    }
    /// Ray parameter of the point nearest to Euclidean p.
    double ParameterOf(const glm::dvec3& p) const {
        return glm::dot(p - origin, direction) * invDirLength2;
    }
};

/// Two doubles in one SSE register (GCC/Clang vector extension): the two plane components of a
/// projected net side by side. Each operation on it is the per-component IEEE operation, so
/// sums written in the same order give the same doubles as the scalar code.
typedef double NetPair __attribute__((vector_size(16)));

/// Projects (degU+1)*(degV+1) homogeneous points (u fastest) onto the planes; the same doubles
/// as planes.Project per point.
inline void ProjectNet(const RayPlanes& planes, const glm::dvec4* points, int count,
                       glm::dvec2* out) {
    const NetPair nx = {planes.n1.x, planes.n2.x}, ny = {planes.n1.y, planes.n2.y};
    const NetPair nz = {planes.n1.z, planes.n2.z}, nd = {planes.d1, planes.d2};
    for (int k = 0; k < count; ++k) {
        const glm::dvec4& p = points[k];
        const NetPair g = nx * p.x + ny * p.y + nz * p.z + nd * p.w;
        out[k] = glm::dvec2(g[0], g[1]);
    }
}

/// Bernstein values B[i] and derivatives dB[i] (d/ds) of degree n at s, i = 0..n.
[[gnu::always_inline]] inline void Bernstein(int n, double s, double* B, double* dB) {
    // Degree n-1 values by the triangle recurrence, then B^n and its derivative from them.
    double lower[nurbs::kMaxOrder];
    const double t = 1.0 - s;
    lower[0] = 1.0;
    for (int k = 1; k < n; ++k) {
        double saved = 0.0;
        for (int i = 0; i < k; ++i) {
            double tmp = lower[i];
            lower[i] = saved + t * tmp;
            saved = s * tmp;
        }
        lower[k] = saved;
    }
    if (n == 0) {
        B[0] = 1.0;
        dB[0] = 0.0;
        return;
    }
    for (int i = 0; i <= n; ++i) {
        double left = i > 0 ? lower[i - 1] : 0.0, right = i < n ? lower[i] : 0.0;
        B[i] = s * left + t * right;
        dB[i] = n * (left - right);
    }
}

/// \brief Value and local partials (d/ds, d/dr, s and r in [0,1]) of a projected net.
struct ProjectedEval {
    glm::dvec2 g{0}, gs{0}, gr{0};
};

inline ProjectedEval EvaluateNet(const glm::dvec2* net, int degU, int degV, double s, double r) {
    double bu[nurbs::kMaxOrder], dbu[nurbs::kMaxOrder], bv[nurbs::kMaxOrder], dbv[nurbs::kMaxOrder];
    Bernstein(degU, s, bu, dbu);
    Bernstein(degV, r, bv, dbv);
    ProjectedEval e;
    const int nu = degU + 1;
    for (int j = 0; j <= degV; ++j) {
        glm::dvec2 row{0}, rowS{0};
        const glm::dvec2* p = net + j * nu;
        for (int i = 0; i <= degU; ++i) {
            row += bu[i] * p[i];
            rowS += dbu[i] * p[i];
        }
        e.g += bv[j] * row;
        e.gs += bv[j] * rowS;
        e.gr += dbv[j] * row;
    }
    return e;
}

/// Bernstein values and derivatives in closed form for the degrees that dominate (2 and 3).
template <int N>
[[gnu::always_inline]] inline void BernsteinFixed(double s, double* B, double* dB) {
    const double t = 1.0 - s;
    if constexpr (N == 3) {
        const double s2 = s * s, t2 = t * t, st = s * t;
        B[0] = t2 * t, B[1] = 3 * st * t, B[2] = 3 * st * s, B[3] = s2 * s;
        dB[0] = -3 * t2, dB[1] = 3 * t2 - 6 * st, dB[2] = 6 * st - 3 * s2, dB[3] = 3 * s2;
    } else if constexpr (N == 2) {
        B[0] = t * t, B[1] = 2 * s * t, B[2] = s * s;
        dB[0] = -2 * t, dB[1] = 2 * (t - s), dB[2] = 2 * s;
    } else if constexpr (N == 1) {  // the same values as Bernstein(1, ...)
        B[0] = t, B[1] = s;
        dB[0] = -1, dB[1] = 1;
    } else {
        Bernstein(N, s, B, dB);
    }
}

/// EvaluateNet with the degrees known at compile time (the common bicubic and biquadratic
/// pieces): closed-form basis and unrolled sums on plain doubles.
template <int DU, int DV>
inline ProjectedEval EvaluateNetFixed(const glm::dvec2* net, double s, double r) {
    double bu[DU + 1], dbu[DU + 1], bv[DV + 1], dbv[DV + 1];
    BernsteinFixed<DU>(s, bu, dbu);
    BernsteinFixed<DV>(r, bv, dbv);
    // Both components at once (NetPair); per component the same sums in the same order as the
    // scalar form (x, y separately), so the same doubles.
    NetPair g = {0, 0}, gs = {0, 0}, gr = {0, 0};
    for (int j = 0; j <= DV; ++j) {
        NetPair row = {0, 0}, rowS = {0, 0};
        for (int i = 0; i <= DU; ++i) {
            const glm::dvec2& q = net[i + j * (DU + 1)];
            const NetPair pq = {q.x, q.y};
            row += bu[i] * pq;
            rowS += dbu[i] * pq;
        }
        g += bv[j] * row;
        gs += bv[j] * rowS;
        gr += dbv[j] * row;
    }
    ProjectedEval e;
    e.g = {g[0], g[1]};
    e.gs = {gs[0], gs[1]};
    e.gr = {gr[0], gr[1]};
    return e;
}

/// Dispatches to a fixed-degree evaluation where one exists.
inline ProjectedEval EvaluateNetAny(const glm::dvec2* net, int degU, int degV, double s, double r) {
    if (degU == 3 && degV == 3) return EvaluateNetFixed<3, 3>(net, s, r);
    if (degU == 2 && degV == 2) return EvaluateNetFixed<2, 2>(net, s, r);
    if (degU == 2 && degV == 3) return EvaluateNetFixed<2, 3>(net, s, r);
    if (degU == 3 && degV == 2) return EvaluateNetFixed<3, 2>(net, s, r);
    // Bilinear and ruled pieces (flat faces, extrusions: the phone example).
    if (degU == 1 && degV == 1) return EvaluateNetFixed<1, 1>(net, s, r);
    if (degU == 1 && degV == 2) return EvaluateNetFixed<1, 2>(net, s, r);
    if (degU == 2 && degV == 1) return EvaluateNetFixed<2, 1>(net, s, r);
    if (degU == 1 && degV == 3) return EvaluateNetFixed<1, 3>(net, s, r);
    if (degU == 3 && degV == 1) return EvaluateNetFixed<3, 1>(net, s, r);
    return EvaluateNet(net, degU, degV, s, r);
}

/// Homogeneous point of a Bézier piece at local (s, r), closed-form basis for fixed degrees: the
/// final point of a converged Newton (callgrind put the generic de Casteljau path at ~21 % of a
/// camera ray). Same sums as the kernel's evaluation; the tests check it against the kernel.
template <int DU, int DV>
inline glm::dvec4 EvaluatePointFixed(const glm::dvec4* points, double s, double r) {
    double bu[DU + 1], dbu[DU + 1], bv[DV + 1], dbv[DV + 1];
    BernsteinFixed<DU>(s, bu, dbu);
    BernsteinFixed<DV>(r, bv, dbv);
    // (x, y) and (z, w) in NetPairs: per component the same sums in the same order.
    NetPair xy = {0, 0}, zw = {0, 0};
    for (int j = 0; j <= DV; ++j) {
        NetPair rxy = {0, 0}, rzw = {0, 0};
        for (int i = 0; i <= DU; ++i) {
            const glm::dvec4& q = points[i + j * (DU + 1)];
            rxy += bu[i] * NetPair{q.x, q.y};
            rzw += bu[i] * NetPair{q.z, q.w};
        }
        xy += bv[j] * rxy;
        zw += bv[j] * rzw;
    }
    return {xy[0], xy[1], zw[0], zw[1]};
}

/// The piece's homogeneous point at surface parameters (u, v): fixed-degree fast path where one
/// exists, the kernel's evaluator otherwise.
[[gnu::always_inline]] inline glm::dvec4 EvaluatePieceHomogeneous(const nurbs::BezierPatch& piece,
                                                                  double u, double v) {
    const double s = (u - piece.u0) / (piece.u1 - piece.u0),
                 r = (v - piece.v0) / (piece.v1 - piece.v0);
    const glm::dvec4* p = piece.points.data();
    if (piece.degreeU == 3 && piece.degreeV == 3) return EvaluatePointFixed<3, 3>(p, s, r);
    if (piece.degreeU == 2 && piece.degreeV == 2) return EvaluatePointFixed<2, 2>(p, s, r);
    if (piece.degreeU == 2 && piece.degreeV == 3) return EvaluatePointFixed<2, 3>(p, s, r);
    if (piece.degreeU == 3 && piece.degreeV == 2) return EvaluatePointFixed<3, 2>(p, s, r);
    if (piece.degreeU == 1 && piece.degreeV == 1) return EvaluatePointFixed<1, 1>(p, s, r);
    if (piece.degreeU == 1 && piece.degreeV == 2) return EvaluatePointFixed<1, 2>(p, s, r);
    if (piece.degreeU == 2 && piece.degreeV == 1) return EvaluatePointFixed<2, 1>(p, s, r);
    if (piece.degreeU == 1 && piece.degreeV == 3) return EvaluatePointFixed<1, 3>(p, s, r);
    if (piece.degreeU == 3 && piece.degreeV == 1) return EvaluatePointFixed<3, 1>(p, s, r);
    return piece.EvaluateHomogeneous(u, v);
}

}  // namespace nsc::render
