#include "renderer/shapes/lathe.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/roots.h"

namespace nsc::shapes {

namespace {

// Below this |dy| a ray counts as horizontal, below this dx^2 + dz^2 as parallel to the axis.
constexpr double kFlat = 1e-12;
constexpr double kAxial = 1e-24;

}  // namespace

std::vector<LatheSegment> LatheSegments(const scene::Lathe& s) {
    const int n = static_cast<int>(s.points.size());
    const int per = SplinePointsPerSegment(s.spline);
    // Bezier pieces take four points each; the others overlap, one piece a point.
    const int step = s.spline == scene::SplineKind::Bezier ? 4 : 1;
    std::vector<LatheSegment> out;
    for (int i = 0; i + per <= n; i += step)
        out.push_back(MakeSplineSegment(s.spline, &s.points[i]));
    return out;
}

std::unique_ptr<Shape> LatheShape::Create(const scene::Lathe& s) {
    return std::make_unique<LatheShape>(LatheSegments(s), SplineDegree(s.spline));
}

LatheShape::LatheShape(std::vector<LatheSegment> segments, int degree)
    : segments_(std::move(segments)), degree_(degree) {
    radius_ = rAbs_ = -math::kInfinity;
    rMin_ = math::kInfinity;
    yMin_ = math::kInfinity;
    yMax_ = -math::kInfinity;
    for (const LatheSegment& s : segments_) {
        radius_ = std::max(radius_, s.xMax);
        rMin_ = std::min(rMin_, s.xMin);
        rAbs_ = std::max({rAbs_, s.xMax, -s.xMin});
        yMin_ = std::min(yMin_, s.yMin);
        yMax_ = std::max(yMax_, s.yMax);
    }
}

Bounds3 LatheShape::ObjectBounds() const {
    // POV-Ray's box: the largest radius of the profile's bounds, its lowest and highest point.
    if (segments_.empty()) return Bounds3();
    return Bounds3(glm::dvec3(-radius_, yMin_, -radius_), glm::dvec3(radius_, yMax_, radius_));
}

template <class Visit>
void LatheShape::Crossings(const Ray& ray, double tMin, double tMax, Visit&& visit) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0) || segments_.empty()) return;
    const glm::dvec3 d = ray.direction / len, p = ray.origin;
    double kLo = tMin * len, kHi = tMax * len;  // distances along the unit direction
    if (!ClipToCylinder(p, d, rAbs_, yMin_, yMax_, kLo, kHi)) return;
    const double q = d.x * d.x + d.z * d.z, m = d.x * p.x + d.z * p.z;
    const double p2 = p.x * p.x + p.z * p.z;
    const bool flat = std::abs(d.y) < kFlat, axial = q < kAxial;
    const auto emit = [&](double k, int segment, double u) {
        const double t = k / len;
        if (t > tMin && t < tMax) visit(t, segment, u);
    };
    // Both crossings of the circle of radius r (height p.y) by a horizontal ray.
    const auto circle = [&](double r, int segment, double u) {
        double k0, k1;
        const int n = math::SolveQuadratic(q, 2 * m, p2 - r * r, &k0, &k1);
        if (n >= 1) emit(k0, segment, u);
        if (n == 2 && k1 != k0) emit(k1, segment, u);
    };
    for (int si = 0; si < static_cast<int>(segments_.size()); ++si) {
        const LatheSegment& s = segments_[si];
        double lo = kLo, hi = kHi;
        const double reach = std::max(s.xMax, -s.xMin);
        if (!ClipToCylinder(p, d, reach, s.yMin, s.yMax, lo, hi)) continue;
        const double ys[4] = {s.d.y - p.y, s.c.y, s.b.y, s.a.y};
        const double rs[4] = {s.d.x, s.c.x, s.b.x, s.a.x};
        double roots[2 * math::kMaxPolynomialDegree];
        if (flat) {  // y(u) = p.y, then the circle there
            const int n = CubicRootsInUnit(ys, 0.0, roots);
            for (int i = 0; i < n; ++i) circle(s.At(roots[i]).x, si, roots[i]);
            continue;
        }
        int n = 0;
        if (axial) {  // r(u) = +-|pxz|, then the height there
            const double rho = std::sqrt(p2);
            n = CubicRootsInUnit(rs, rho, roots);
            if (rho > 0) n += CubicRootsInUnit(rs, -rho, roots + n);
        } else {
            // (y - py)^2 q + 2 dy m (y - py) + dy^2 (|pxz|^2 - r^2) = 0, y and r cubics in u.
            double f[7] = {0, 0, 0, 0, 0, 0, 0};
            for (int i = 0; i <= degree_; ++i) {
                f[i] += 2 * d.y * m * ys[i];
                for (int j = 0; j <= degree_; ++j)
                    f[i + j] += q * ys[i] * ys[j] - d.y * d.y * rs[i] * rs[j];
            }
            f[0] += d.y * d.y * p2;
            n = math::SolvePolynomial(std::span<const double>(f, 2 * degree_ + 1), 0.0, 1.0, roots);
        }
        for (int i = 0; i < n; ++i) {
            const double u = roots[i];
            const glm::dvec2 at = s.At(u);
            double k = (at.y - p.y) / d.y;
            if (std::abs(d.y) < 1e-3 && !axial) {
                // Nearly horizontal: the height pins k badly; take the circle crossing whose
                // height is nearest the curve's.
                double k0, k1;
                const int nk = math::SolveQuadratic(q, 2 * m, p2 - at.x * at.x, &k0, &k1);
                if (nk == 0) continue;
                k = std::abs(p.y + k0 * d.y - at.y) <= std::abs(p.y + k1 * d.y - at.y) ? k0 : k1;
            }
            emit(k, si, u);
        }
    }
}

LocalHit LatheShape::MakeHit(const Ray& ray, double t, int segment, double u) const {
    const glm::dvec3 p = ray.At(t);
    const double r2 = p.x * p.x + p.z * p.z;
    LocalHit h;
    h.t = t;
    h.ns = glm::dvec3(0.0);
    double theta = 0;
    if (r2 > 1e-10) {
        const double r = std::sqrt(r2);
        const glm::dvec2 slope = segments_[segment].Slope(u);
        h.n = glm::dvec3(slope.y * p.x, -slope.x * r, slope.y * p.z);
        theta = TurnFraction(p.x, p.z);
    } else {
        h.n = glm::dvec3(0, 1, 0);
    }
    if (h.n == glm::dvec3(0.0)) h.n = glm::dvec3(0, 1, 0);
    h.uv = glm::dvec2(theta, std::min(1.0, (segment + u) / static_cast<double>(segments_.size())));
    return h;
}

int LatheShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    int n = 0;
    Crossings(ray, tMin, tMax, [&](double t, int segment, double u) {
        if (n < maxHits) out[n++] = MakeHit(ray, t, segment, u);
    });
    return n;
}

bool LatheShape::Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const {
    double best = math::kInfinity;
    int bestSegment = -1;
    double bestU = 0;
    Crossings(ray, tMin, tMax, [&](double t, int segment, double u) {
        if (t < best) {
            best = t;
            bestSegment = segment;
            bestU = u;
        }
    });
    if (bestSegment < 0) return false;
    *hit = MakeHit(ray, best, bestSegment, bestU);
    return true;
}

bool LatheShape::Inside(const glm::dvec3& p) const {
    // POV-Ray's test: an odd number of profile crossings at p's height beyond its radius,
    // within the annulus of the profile's radii (an open profile holds nothing nearer the axis).
    if (segments_.empty() || p.y < yMin_ || p.y > yMax_) return false;
    const double r = std::sqrt(p.x * p.x + p.z * p.z);
    if (r < rMin_ || r > radius_) return false;
    int crossings = 0;
    for (const LatheSegment& s : segments_) {
        if (p.y < s.yMin - 1e-10 || p.y > s.yMax + 1e-10) continue;
        const double ys[4] = {s.d.y, s.c.y, s.b.y, s.a.y};
        double roots[3];
        const int n = CubicRootsInUnit(ys, p.y, roots);
        for (int i = 0; i < n; ++i)
            if (s.At(roots[i]).x >= r) ++crossings;
    }
    return (crossings & 1) != 0;
}

}  // namespace nsc::shapes
