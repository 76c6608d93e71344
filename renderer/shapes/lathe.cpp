#include "renderer/shapes/lathe.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/roots.h"

namespace nsc::shapes {

namespace {

using Spline = scene::Lathe::Spline;

// Below this |dy| a ray counts as horizontal, below this dx^2 + dz^2 as parallel to the axis.
constexpr double kFlat = 1e-12;
constexpr double kAxial = 1e-24;

void Extend(LatheSegment& s, glm::dvec2 p) {
    s.rMin = std::min(s.rMin, p.x);
    s.rMax = std::max(s.rMax, p.x);
    s.yMin = std::min(s.yMin, p.y);
    s.yMax = std::max(s.yMax, p.y);
}

// The bounds of an interpolating segment: its ends and the extremes of r and y inside.
void BoundCurve(LatheSegment& s) {
    const glm::dvec2 p0 = s.At(0), p1 = s.At(1);
    s.rMin = s.rMax = p0.x;
    s.yMin = s.yMax = p0.y;
    Extend(s, p1);
    for (int axis = 0; axis < 2; ++axis) {
        double u[2];
        const int n = math::SolveQuadratic(3 * s.a[axis], 2 * s.b[axis], s.c[axis], &u[0], &u[1]);
        for (int i = 0; i < n; ++i)
            if (u[i] >= 0 && u[i] <= 1) Extend(s, s.At(u[i]));
    }
}

// Real roots in [0, 1] of the cubic (c[0] + c[1] u + c[2] u^2 + c[3] u^3) - value.
int CubicRoots(const double* c, double value, double* roots) {
    const double shifted[4] = {c[0] - value, c[1], c[2], c[3]};
    return math::SolvePolynomial(shifted, 0.0, 1.0, roots);
}

// Narrows [lo, hi] (ray distances along the unit direction d) to where the ray is inside the
// cylinder r <= radius between heights y0 and y1; false when nothing is left.
bool ClipToCylinder(const glm::dvec3& p, const glm::dvec3& d, double radius, double y0, double y1,
                    double& lo, double& hi) {
    const double pad = 1e-9 * (1 + std::max({std::abs(y0), std::abs(y1), radius}));
    y0 -= pad;
    y1 += pad;
    radius += pad;
    if (std::abs(d.y) < kFlat) {
        if (p.y < y0 || p.y > y1) return false;
    } else {
        double k0 = (y0 - p.y) / d.y, k1 = (y1 - p.y) / d.y;
        if (k0 > k1) std::swap(k0, k1);
        lo = std::max(lo, k0);
        hi = std::min(hi, k1);
    }
    const double q = d.x * d.x + d.z * d.z, m = d.x * p.x + d.z * p.z;
    const double c = p.x * p.x + p.z * p.z - radius * radius;
    if (q < kAxial) {
        if (c > 0) return false;
    } else {
        const double disc = m * m - q * c;
        if (disc < 0) return false;
        const double root = std::sqrt(disc);
        lo = std::max(lo, (-m - root) / q);
        hi = std::min(hi, (-m + root) / q);
    }
    return lo <= hi;
}

}  // namespace

std::vector<LatheSegment> LatheSegments(const scene::Lathe& s) {
    const std::vector<glm::dvec2>& p = s.points;
    const int n = static_cast<int>(p.size());
    std::vector<LatheSegment> out;
    switch (s.spline) {
        case Spline::Linear:
            for (int i = 0; i + 1 < n; ++i) {
                LatheSegment g;
                g.c = p[i + 1] - p[i];
                g.d = p[i];
                BoundCurve(g);
                out.push_back(g);
            }
            break;
        case Spline::Quadratic:  // p[i] sets the slope where the segment p[i+1]..p[i+2] starts
            for (int i = 0; i + 2 < n; ++i) {
                LatheSegment g;
                g.b = 0.5 * p[i] - p[i + 1] + 0.5 * p[i + 2];
                g.c = 0.5 * (p[i + 2] - p[i]);
                g.d = p[i + 1];
                BoundCurve(g);
                out.push_back(g);
            }
            break;
        case Spline::Cubic:  // Catmull-Rom: p[i+1]..p[i+2], slopes from their neighbours
            for (int i = 0; i + 3 < n; ++i) {
                LatheSegment g;
                g.a = -0.5 * p[i] + 1.5 * p[i + 1] - 1.5 * p[i + 2] + 0.5 * p[i + 3];
                g.b = p[i] - 2.5 * p[i + 1] + 2.0 * p[i + 2] - 0.5 * p[i + 3];
                g.c = 0.5 * (p[i + 2] - p[i]);
                g.d = p[i + 1];
                BoundCurve(g);
                out.push_back(g);
            }
            break;
        case Spline::Bezier:  // four points a segment: ends p[i], p[i+3], controls between
            for (int i = 0; i + 3 < n; i += 4) {
                LatheSegment g;
                g.a = p[i + 3] - 3.0 * p[i + 2] + 3.0 * p[i + 1] - p[i];
                g.b = 3.0 * p[i + 2] - 6.0 * p[i + 1] + 3.0 * p[i];
                g.c = 3.0 * (p[i + 1] - p[i]);
                g.d = p[i];
                g.rMin = g.rMax = p[i].x;
                g.yMin = g.yMax = p[i].y;
                for (int k = 1; k < 4; ++k) Extend(g, p[i + k]);
                out.push_back(g);
            }
            break;
    }
    return out;
}

std::unique_ptr<Shape> LatheShape::Create(const scene::Lathe& s) {
    const int degree = s.spline == Spline::Linear ? 1 : s.spline == Spline::Quadratic ? 2 : 3;
    return std::make_unique<LatheShape>(LatheSegments(s), degree);
}

LatheShape::LatheShape(std::vector<LatheSegment> segments, int degree)
    : segments_(std::move(segments)), degree_(degree) {
    radius_ = rAbs_ = -math::kInfinity;
    rMin_ = math::kInfinity;
    yMin_ = math::kInfinity;
    yMax_ = -math::kInfinity;
    for (const LatheSegment& s : segments_) {
        radius_ = std::max(radius_, s.rMax);
        rMin_ = std::min(rMin_, s.rMin);
        rAbs_ = std::max({rAbs_, s.rMax, -s.rMin});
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
        const double reach = std::max(s.rMax, -s.rMin);
        if (!ClipToCylinder(p, d, reach, s.yMin, s.yMax, lo, hi)) continue;
        const double ys[4] = {s.d.y - p.y, s.c.y, s.b.y, s.a.y};
        const double rs[4] = {s.d.x, s.c.x, s.b.x, s.a.x};
        double roots[2 * math::kMaxPolynomialDegree];
        if (flat) {  // y(u) = p.y, then the circle there
            const int n = CubicRoots(ys, 0.0, roots);
            for (int i = 0; i < n; ++i) circle(s.At(roots[i]).x, si, roots[i]);
            continue;
        }
        int n = 0;
        if (axial) {  // r(u) = +-|pxz|, then the height there
            const double rho = std::sqrt(p2);
            n = CubicRoots(rs, rho, roots);
            if (rho > 0) n += CubicRoots(rs, -rho, roots + n);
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
        theta = std::atan2(p.z, p.x) / (2 * M_PI);
        if (theta < 0) theta += 1;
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
        const int n = CubicRoots(ys, p.y, roots);
        for (int i = 0; i < n; ++i)
            if (s.At(roots[i]).x >= r) ++crossings;
    }
    return (crossings & 1) != 0;
}

}  // namespace nsc::shapes
