#include "renderer/shapes/prism.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/roots.h"

namespace nsc::shapes {

namespace {

// POV-Ray's EPSILON: a ray direction component below it counts as zero, as does a height.
constexpr double kEpsilon = 1e-10;

}  // namespace

std::vector<SplineSegment> PrismSegments(const scene::Prism& s) {
    std::vector<SplineSegment> out;
    const std::size_t per = static_cast<std::size_t>(SplinePointsPerSegment(s.spline));
    for (const std::uint32_t start : s.segments) {
        if (start + per > s.points.size()) return {};
        glm::dvec2 p[4];
        for (std::size_t k = 0; k < per; ++k)
            p[k] = s.points[s.spline == scene::SplineKind::Bezier ? start + 3 - k : start + k];
        out.push_back(MakeSplineSegment(s.spline, p));
    }
    return out;
}

std::unique_ptr<Shape> PrismShape::Create(const scene::Prism& s) {
    return std::make_unique<PrismShape>(s, PrismSegments(s));
}

PrismShape::PrismShape(const scene::Prism& s, std::vector<SplineSegment> segments)
    : segments_(std::move(segments)),
      degree_(SplineDegree(s.spline)),
      conic_(s.sweep == scene::Prism::Sweep::Conic),
      open_(s.open),
      height1_(std::min(s.height1, s.height2)),
      height2_(std::max(s.height1, s.height2)) {
    if (segments_.empty()) return;
    curveMin_ = glm::dvec2(math::kInfinity);
    curveMax_ = glm::dvec2(-math::kInfinity);
    for (const SplineSegment& g : segments_) {
        curveMin_ = glm::min(curveMin_, glm::dvec2(g.xMin, g.yMin));
        curveMax_ = glm::max(curveMax_, glm::dvec2(g.xMax, g.yMax));
    }
    glm::dvec2 lo = curveMin_, hi = curveMax_;
    if (conic_) {  // the cross-section grows with the height: its corners at both heights
        lo = glm::min(glm::min(curveMin_ * height1_, curveMin_ * height2_),
                      glm::min(curveMax_ * height1_, curveMax_ * height2_));
        hi = glm::max(glm::max(curveMin_ * height1_, curveMin_ * height2_),
                      glm::max(curveMax_ * height1_, curveMax_ * height2_));
    }
    boundsMin_ = glm::dvec3(lo.x, height1_, lo.y);
    boundsMax_ = glm::dvec3(hi.x, height2_, hi.y);
}

Bounds3 PrismShape::ObjectBounds() const {
    if (segments_.empty()) return Bounds3();
    return Bounds3(boundsMin_, boundsMax_);
}

bool PrismShape::InCurve(double x, double z) const {
    if (!(x >= curveMin_.x && x <= curveMax_.x && z >= curveMin_.y && z <= curveMax_.y))
        return false;
    int crossings = 0;
    for (const SplineSegment& g : segments_) {
        if (z < g.yMin || z > g.yMax || x > g.xMax) continue;
        const double ys[4] = {g.d.y, g.c.y, g.b.y, g.a.y};
        double roots[3];
        const int n = CubicRootsInUnit(ys, z, roots);
        for (int i = 0; i < n; ++i)
            if (g.At(roots[i]).x - x >= 0) ++crossings;
    }
    return (crossings & 1) != 0;
}

template <class Visit>
void PrismShape::Crossings(const Ray& ray, double tMin, double tMax, Visit&& visit) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0) || segments_.empty()) return;
    const glm::dvec3 d = ray.direction / len, p = ray.origin;
    const auto emit = [&](double k, const glm::dvec3& n) {
        const double t = k / len;
        if (t > tMin && t < tMax) visit(t, n);
    };
    if (std::abs(d.y) < kEpsilon) {
        if (p.y < height1_ || p.y > height2_) return;
    } else if (!open_) {
        for (const double h : {height2_, height1_}) {
            if (conic_ && std::abs(h) <= kEpsilon) continue;  // the apex: no cap
            const double k = (h - p.y) / d.y;
            const double scale = conic_ ? h : 1.0;
            if (InCurve((p.x + k * d.x) / scale, (p.z + k * d.z) / scale))
                emit(k, glm::dvec3(0, 1, 0));
        }
    }
    if (std::abs(d.x) <= kEpsilon && std::abs(d.z) <= kEpsilon) return;  // along the sides
    // The conic sweep's plane through the ray and the apex: k1 x + k2 z + k3 = 0 at height 1.
    const double k1 = p.z * d.y - p.y * d.z, k2 = p.y * d.x - p.x * d.y, k3 = p.x * d.z - p.z * d.x;
    for (const SplineSegment& g : segments_) {
        if (!conic_ && ((d.x >= 0 && p.x > g.xMax) || (d.x <= 0 && p.x < g.xMin) ||
                        (d.z >= 0 && p.z > g.yMax) || (d.z <= 0 && p.z < g.yMin)))
            continue;  // the shadow of the ray in x-z leaves the piece's rectangle behind
        const glm::dvec2 coef[4] = {g.d, g.c, g.b, g.a};
        double f[4];
        for (int i = 0; i < 4; ++i)
            f[i] = conic_ ? coef[i].x * k1 + coef[i].y * k2 : coef[i].x * d.z - coef[i].y * d.x;
        f[0] += conic_ ? k3 : -(p.x * d.z - p.z * d.x);
        double roots[3];
        const int rootCount =
            math::SolvePolynomial(std::span<const double>(f, degree_ + 1), 0.0, 1.0, roots);
        for (int i = 0; i < rootCount; ++i) {
            const double u = roots[i];
            const glm::dvec2 at = g.At(u), slope = g.Slope(u);
            double k;
            if (conic_) {  // p + k d = (at.x, 1, at.y) times the height p.y + k d.y
                const double hx = d.x - at.x * d.y, hz = d.z - at.y * d.y;
                if (std::abs(hx) >= std::abs(hz)) {
                    if (std::abs(hx) <= kEpsilon) continue;
                    k = (at.x * p.y - p.x) / hx;
                } else {
                    if (std::abs(hz) <= kEpsilon) continue;
                    k = (at.y * p.y - p.z) / hz;
                }
            } else {  // the larger component of the shadow's direction pins k best
                k = std::abs(d.x) >= std::abs(d.z) ? (at.x - p.x) / d.x : (at.y - p.z) / d.z;
            }
            const double h = p.y + k * d.y;
            if (h < height1_ || h > height2_) continue;
            glm::dvec3 n(slope.y, 0, -slope.x);
            if (conic_) {
                const glm::dvec3 q = p + k * d;
                n = std::abs(q.y) > kEpsilon ? glm::dvec3(n.x, -(q.x * n.x + q.z * n.z) / q.y, n.z)
                                             : glm::dvec3(0, 1, 0);
            }
            if (n == glm::dvec3(0.0)) n = glm::dvec3(0, 1, 0);
            emit(k, n);
        }
    }
}

int PrismShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    int n = 0;
    Crossings(ray, tMin, tMax,
              [&](double t, const glm::dvec3& normal) { PushHit(out, n, maxHits, t, normal); });
    return n;
}

bool PrismShape::Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const {
    bool found = false;
    Crossings(ray, tMin, tMax, [&](double t, const glm::dvec3& normal) {
        if (!found || t < hit->t) *hit = LocalHit{t, normal, glm::dvec3(0.0), glm::dvec2(0.0)};
        found = true;
    });
    return found;
}

bool PrismShape::Inside(const glm::dvec3& p) const {
    // POV-Ray's half-open height range: the top cap's plane is outside.
    if (segments_.empty() || !(p.y >= height1_ && p.y < height2_)) return false;
    if (!conic_) return InCurve(p.x, p.z);
    if (std::abs(p.y) <= kEpsilon) return false;
    return InCurve(p.x / p.y, p.z / p.y);
}

}  // namespace nsc::shapes
