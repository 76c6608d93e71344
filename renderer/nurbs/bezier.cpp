#include "renderer/nurbs/bezier.h"

#include "renderer/nurbs/basis.h"

namespace nsc::nurbs {

namespace {

double Local(double x, double a, double b) {
    return b > a ? (x - a) / (b - a) : 0.0;
}

// One de Casteljau split of a polygon (stride in points) at local t: the left polygon's points
// are the first points of each level, the right polygon's the last.
void SplitPolygon(const glm::dvec4* in, int degree, int stride, double t, glm::dvec4* left,
                  glm::dvec4* right, int outStride) {
    glm::dvec4 tmp[kMaxOrder] = {};
    for (int i = 0; i <= degree; ++i) tmp[i] = in[i * stride];
    left[0] = tmp[0];
    right[degree * outStride] = tmp[degree];
    for (int k = 1; k <= degree; ++k) {
        for (int i = 0; i <= degree - k; ++i) tmp[i] = (1.0 - t) * tmp[i] + t * tmp[i + 1];
        left[k * outStride] = tmp[0];
        right[(degree - k) * outStride] = tmp[degree - k];
    }
}

}  // namespace

glm::dvec4 DeCasteljau(const glm::dvec4* points, int degree, int stride, double t) {
    glm::dvec4 tmp[kMaxOrder];
    for (int i = 0; i <= degree; ++i) tmp[i] = points[i * stride];
    const double s = 1.0 - t;
    for (int k = 1; k <= degree; ++k)
        for (int i = 0; i <= degree - k; ++i) tmp[i] = s * tmp[i] + t * tmp[i + 1];
    return tmp[0];
}

glm::dvec3 BezierPatch::Euclidean(int i, int j) const {
    const glm::dvec4& p = At(i, j);
    return glm::dvec3(p) / p.w;
}

bool BezierPatch::IsRational() const {
    for (const auto& p : points)
        if (p.w != points[0].w) return true;
    return false;
}

glm::dvec4 BezierPatch::EvaluateHomogeneous(double u, double v) const {
    glm::dvec4 column[kMaxOrder];
    const double tu = Local(u, u0, u1);
    for (int j = 0; j <= degreeV; ++j)
        column[j] = DeCasteljau(&points[j * (degreeU + 1)], degreeU, 1, tu);
    return DeCasteljau(column, degreeV, 1, Local(v, v0, v1));
}

glm::dvec3 BezierPatch::Evaluate(double u, double v) const {
    const glm::dvec4 h = EvaluateHomogeneous(u, v);
    return glm::dvec3(h) / h.w;
}

Bounds3 BezierPatch::HullBounds() const {
    Bounds3 b;
    for (const auto& p : points) b.Extend(glm::dvec3(p) / p.w);
    return b;
}

void SubdivideU(const BezierPatch& patch, double u, BezierPatch* lo, BezierPatch* hi) {
    BezierPatch a = patch, b = patch;  // copies keep degree, v interval, span ids
    const double t = Local(u, patch.u0, patch.u1);
    const int nu = patch.degreeU + 1;
    for (int j = 0; j <= patch.degreeV; ++j)
        SplitPolygon(&patch.points[j * nu], patch.degreeU, 1, t, &a.points[j * nu],
                     &b.points[j * nu], 1);
    a.u1 = u;
    b.u0 = u;
    *lo = std::move(a);
    *hi = std::move(b);
}

void SubdivideV(const BezierPatch& patch, double v, BezierPatch* lo, BezierPatch* hi) {
    BezierPatch a = patch, b = patch;
    const double t = Local(v, patch.v0, patch.v1);
    const int nu = patch.degreeU + 1;
    for (int i = 0; i < nu; ++i)
        SplitPolygon(&patch.points[i], patch.degreeV, nu, t, &a.points[i], &b.points[i], nu);
    a.v1 = v;
    b.v0 = v;
    *lo = std::move(a);
    *hi = std::move(b);
}

BezierPatch SubPatch(const BezierPatch& patch, double ua, double ub, double va, double vb) {
    BezierPatch cur = patch, lo, hi;
    if (ua > cur.u0 && ua < cur.u1) {
        SubdivideU(cur, ua, &lo, &hi);
        cur = std::move(hi);
    }
    if (ub > cur.u0 && ub < cur.u1) {
        SubdivideU(cur, ub, &lo, &hi);
        cur = std::move(lo);
    }
    if (va > cur.v0 && va < cur.v1) {
        SubdivideV(cur, va, &lo, &hi);
        cur = std::move(hi);
    }
    if (vb > cur.v0 && vb < cur.v1) {
        SubdivideV(cur, vb, &lo, &hi);
        cur = std::move(lo);
    }
    return cur;
}

}  // namespace nsc::nurbs
