#include "renderer/shapes/poly.h"

#include <algorithm>
#include <cmath>

namespace nsc::shapes {

namespace {

// POV-Ray's: crossings nearer the ray's origin than this (in object space) are the surface the
// ray starts on, and points where the polynomial is below it are inside.
constexpr double kDepthTolerance = 1e-4;
constexpr double kInsideTolerance = 1e-4;
// POV-Ray's MAX_DISTANCE: farther roots are not looked for. Along a direction where the
// leading coefficient should vanish, rounding leaves a tiny one and a spurious root near 1e16.
constexpr double kMaxDistance = 1e7;

constexpr int kMaxOrder = math::kMaxPolyDegree;

// powers[m] = v^m for m <= order.
void Powers(double v, int order, double* powers) {
    powers[0] = 1;
    for (int m = 1; m <= order; ++m) powers[m] = powers[m - 1] * v;
}

}  // namespace

std::unique_ptr<Shape> PolyShape::Create(const scene::Poly& s) {
    return std::make_unique<PolyShape>(s);
}

PolyShape::PolyShape(const scene::Poly& s)
    : order_(s.order), method_(s.sturm ? math::RootMethod::Sturm : math::RootMethod::Auto) {
    // POV-Ray's term order: the power of x from the order down, then y's, then z's.
    std::size_t term = 0;
    for (int i = order_; i >= 0; --i)
        for (int j = order_ - i; j >= 0; --j)
            for (int k = order_ - i - j; k >= 0; --k, ++term)
                if (term < s.coefficients.size() && s.coefficients[term] != 0.0)
                    terms_.push_back({i, j, k, s.coefficients[term]});
}

Bounds3 PolyShape::ObjectBounds() const {
    return Bounds3(glm::dvec3(-math::kInfinity), glm::dvec3(math::kInfinity));
}

double PolyShape::Value(const glm::dvec3& p) const {
    double x[kMaxOrder + 1], y[kMaxOrder + 1], z[kMaxOrder + 1];
    Powers(p.x, order_, x);
    Powers(p.y, order_, y);
    Powers(p.z, order_, z);
    double v = 0;
    for (const Term& t : terms_) v += t.c * x[t.i] * y[t.j] * z[t.k];
    return v;
}

glm::dvec3 PolyShape::Gradient(const glm::dvec3& p) const {
    double x[kMaxOrder + 1], y[kMaxOrder + 1], z[kMaxOrder + 1];
    Powers(p.x, order_, x);
    Powers(p.y, order_, y);
    Powers(p.z, order_, z);
    glm::dvec3 g(0.0);
    for (const Term& t : terms_) {
        if (t.i > 0) g.x += t.i * t.c * x[t.i - 1] * y[t.j] * z[t.k];
        if (t.j > 0) g.y += t.j * t.c * x[t.i] * y[t.j - 1] * z[t.k];
        if (t.k > 0) g.z += t.k * t.c * x[t.i] * y[t.j] * z[t.k - 1];
    }
    return g;
}

int PolyShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0) || terms_.empty()) return 0;
    const glm::dvec3 d = ray.direction / len;
    // The polynomial along the ray is expanded about the ray's point nearest the object-space
    // origin, where the surface's terms are of moderate size: expanding about a far camera
    // would subtract large, nearly equal terms in every coefficient.
    const double s0 = -glm::dot(ray.origin, d);
    const glm::dvec3 o = ray.origin + s0 * d;
    // axis[a][m][h]: the coefficient of u^h in (o_a + u d_a)^m.
    double axis[3][kMaxOrder + 1][kMaxOrder + 1];
    for (int a = 0; a < 3; ++a) {
        axis[a][0][0] = 1;
        for (int m = 1; m <= order_; ++m) {
            for (int h = 0; h <= m; ++h) {
                const double keep = h < m ? axis[a][m - 1][h] * o[a] : 0.0;
                const double grow = h > 0 ? axis[a][m - 1][h - 1] * d[a] : 0.0;
                axis[a][m][h] = keep + grow;
            }
        }
    }
    double coeffs[kMaxOrder + 1] = {};
    for (const Term& t : terms_) {
        double xy[2 * kMaxOrder + 1] = {};
        for (int h1 = 0; h1 <= t.i; ++h1)
            for (int h2 = 0; h2 <= t.j; ++h2) xy[h1 + h2] += axis[0][t.i][h1] * axis[1][t.j][h2];
        for (int h12 = 0; h12 <= t.i + t.j; ++h12)
            for (int h3 = 0; h3 <= t.k; ++h3) coeffs[h12 + h3] += t.c * xy[h12] * axis[2][t.k][h3];
    }
    // Object-space distances along the ray from its origin are u + s0.
    const double lo = std::max(tMin * len, kDepthTolerance) - s0;
    const double hi = std::min(tMax * len, kMaxDistance) - s0;
    double roots[kMaxOrder];
    const int nr =
        math::PolynomialRoots(std::span<const double>(coeffs, order_ + 1), lo, hi, roots, method_);
    int n = 0;
    for (int r = 0; r < nr; ++r) {
        const double t = (roots[r] + s0) / len;
        if (!(t > tMin && t < tMax)) continue;
        glm::dvec3 g = Gradient(o + roots[r] * d);
        // Where the gradient vanishes (a singular point) POV-Ray's normal is +x.
        // Far out with large coefficients it may overflow: its direction is then lost too.
        const double g2 = glm::dot(g, g);
        if (!(g2 > 0.0) || !std::isfinite(g2)) g = glm::dvec3(1, 0, 0);
        PushHit(out, n, maxHits, t, g);
    }
    return n;
}

bool PolyShape::Inside(const glm::dvec3& p) const {
    return Value(p) < kInsideTolerance;
}

}  // namespace nsc::shapes
