#include "renderer/shapes/sor.h"

#include <algorithm>
#include <cmath>

#include <glm/mat4x4.hpp>

#include "renderer/math/roots.h"
#include "renderer/shapes/profile_spline.h"

namespace nsc::shapes {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
constexpr double kCapArea = 1e-4;   // POV-Ray's DEPTH_TOLERANCE: smaller caps are not drawn

}  // namespace

std::vector<SorSegment> SorSegments(const scene::Sor& s) {
    std::vector<SorSegment> out;
    const std::vector<glm::dvec2>& p = s.points;
    for (std::size_t i = 0; i + 3 < p.size(); ++i) {
        const double dy0 = p[i + 2].y - p[i].y, dy1 = p[i + 3].y - p[i + 1].y;
        if (std::abs(dy0) < kEpsilon || std::abs(dy1) < kEpsilon) return {};
        // r^2 and its slope at both ends, solved for the cubic's coefficients in y.
        const double values[4] = {p[i + 1].x * p[i + 1].x, p[i + 2].x * p[i + 2].x,
                                  2 * p[i + 1].x * (p[i + 2].x - p[i].x) / dy0,
                                  2 * p[i + 2].x * (p[i + 3].x - p[i + 1].x) / dy1};
        glm::dmat4 m(0.0);  // rows: value at y1, value at y2, slope at y1, slope at y2
        const double ys[2] = {p[i + 1].y, p[i + 2].y};
        for (int e = 0; e < 2; ++e) {
            const double w = ys[e];
            const glm::dvec4 value(w * w * w, w * w, w, 1), slope(3 * w * w, 2 * w, 1, 0);
            for (int c = 0; c < 4; ++c) {
                m[c][e] = value[c];
                m[c][2 + e] = slope[c];
            }
        }
        const glm::dvec4 coef =
            glm::inverse(m) * glm::dvec4(values[0], values[1], values[2], values[3]);
        SorSegment g;
        g.a = std::abs(coef[0]) < kEpsilon ? 0.0 : coef[0];
        g.b = std::abs(coef[1]) < kEpsilon ? 0.0 : coef[1];
        g.c = std::abs(coef[2]) < kEpsilon ? 0.0 : coef[2];
        g.d = std::abs(coef[3]) < kEpsilon ? 0.0 : coef[3];
        g.y1 = ys[0];
        g.y2 = ys[1];
        g.rMin = std::min(p[i + 1].x, p[i + 2].x);
        g.rMax = std::max(p[i + 1].x, p[i + 2].x);
        double u[2];
        const int n = math::SolveQuadratic(3 * g.a, 2 * g.b, g.c, &u[0], &u[1]);
        for (int k = 0; k < n; ++k)
            if (u[k] >= g.y1 && u[k] <= g.y2) {
                const double r = std::sqrt(std::max(0.0, g.RadiusSquared(u[k])));
                g.rMin = std::min(g.rMin, r);
                g.rMax = std::max(g.rMax, r);
            }
        out.push_back(g);
    }
    return out;
}

std::unique_ptr<Shape> SorShape::Create(const scene::Sor& s) {
    return std::make_unique<SorShape>(SorSegments(s), s.open);
}

SorShape::SorShape(std::vector<SorSegment> segments, bool open)
    : segments_(std::move(segments)), open_(open) {
    if (segments_.empty()) return;
    height1_ = math::kInfinity;
    height2_ = -math::kInfinity;
    for (const SorSegment& g : segments_) {
        radius_ = std::max(radius_, g.rMax);
        height1_ = std::min(height1_, g.y1);
        height2_ = std::max(height2_, g.y2);
    }
    base2_ = std::max(0.0, segments_.front().RadiusSquared(segments_.front().y1));
    cap2_ = std::max(0.0, segments_.back().RadiusSquared(segments_.back().y2));
}

Bounds3 SorShape::ObjectBounds() const {
    if (segments_.empty()) return Bounds3();
    return Bounds3(glm::dvec3(-radius_, height1_, -radius_),
                   glm::dvec3(radius_, height2_, radius_));
}

template <class Visit>
void SorShape::Crossings(const Ray& ray, double tMin, double tMax, Visit&& visit) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0) || segments_.empty()) return;
    const glm::dvec3 d = ray.direction / len, p = ray.origin;
    double kLo = tMin * len, kHi = tMax * len;  // distances along the unit direction
    if (!ClipToCylinder(p, d, radius_, height1_, height2_, kLo, kHi)) return;
    const auto emit = [&](double k, Part part, int segment) {
        const double t = k / len;
        if (t > tMin && t < tMax) visit(t, part, segment);
    };
    if (!open_ && std::abs(d.y) > kEpsilon) {
        const auto cap = [&](double h, double r2, Part part) {
            if (r2 <= kCapArea) return;
            const double k = (h - p.y) / d.y;
            const double u = p.x + k * d.x, v = p.z + k * d.z;
            if (u * u + v * v <= r2) emit(k, part, 0);
        };
        cap(height1_, base2_, Part::Base);
        cap(height2_, cap2_, Part::Cap);
    }
    const double q = d.x * d.x + d.z * d.z, m = d.x * p.x + d.z * p.z;
    const double p2 = p.x * p.x + p.z * p.z;
    for (int si = 0; si < static_cast<int>(segments_.size()); ++si) {
        const SorSegment& g = segments_[si];
        double lo = kLo, hi = kHi;
        if (!ClipToCylinder(p, d, g.rMax, g.y1, g.y2, lo, hi)) continue;
        // r^2(py + k dy) - |pxz + k dxz|^2 = 0 as a cubic in k.
        const double py = p.y, dy = d.y;
        const double f[4] = {g.RadiusSquared(py) - p2,
                             dy * ((3 * g.a * py + 2 * g.b) * py + g.c) - 2 * m,
                             dy * dy * (3 * g.a * py + g.b) - q, g.a * dy * dy * dy};
        double roots[3];
        const int n = math::SolvePolynomial(f, lo, hi, roots);
        for (int i = 0; i < n; ++i) {
            const double h = py + roots[i] * dy;
            if (h >= g.y1 && h <= g.y2) emit(roots[i], Part::Curve, si);
        }
    }
}

LocalHit SorShape::MakeHit(const Ray& ray, double t, Part part, int segment) const {
    const glm::dvec3 p = ray.At(t);
    LocalHit h;
    h.t = t;
    const double r2 = p.x * p.x + p.z * p.z;
    h.uv.x = r2 > kEpsilon ? TurnFraction(p.x, p.z) : 0.0;
    switch (part) {
        case Part::Curve: {
            const SorSegment& g = segments_[segment];
            const double slope = (3 * g.a * p.y + 2 * g.b) * p.y + g.c;
            h.n = glm::dvec3(p.x, -0.5 * slope, p.z);
            const double count = static_cast<double>(segments_.size());
            h.uv.y = ((p.y - g.y1) / (g.y2 - g.y1) + segment) / count;
            break;
        }
        case Part::Base:
            h.n = glm::dvec3(0, -1, 0);
            h.uv.y = std::sqrt(r2) / std::sqrt(base2_) - 1;
            break;
        case Part::Cap:
            h.n = glm::dvec3(0, 1, 0);
            h.uv.y = 2 - std::sqrt(r2) / std::sqrt(cap2_);
            break;
    }
    if (h.n == glm::dvec3(0.0)) h.n = glm::dvec3(0, 1, 0);
    return h;
}

int SorShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    int n = 0;
    Crossings(ray, tMin, tMax, [&](double t, Part part, int segment) {
        if (n < maxHits) out[n++] = MakeHit(ray, t, part, segment);
    });
    return n;
}

bool SorShape::Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const {
    double best = math::kInfinity;
    Part bestPart = Part::Curve;
    int bestSegment = -1;
    Crossings(ray, tMin, tMax, [&](double t, Part part, int segment) {
        if (t < best) {
            best = t;
            bestPart = part;
            bestSegment = segment;
        }
    });
    if (best == math::kInfinity) return false;
    *hit = MakeHit(ray, best, bestPart, std::max(bestSegment, 0));
    return true;
}

bool SorShape::Inside(const glm::dvec3& p) const {
    // POV-Ray's test: within the bounding cylinder, and nearer the axis than the first piece
    // whose heights hold p's.
    if (segments_.empty() || p.y < height1_ || p.y > height2_) return false;
    const double r2 = p.x * p.x + p.z * p.z;
    if (r2 > radius_ * radius_) return false;
    for (const SorSegment& g : segments_)
        if (p.y >= g.y1 && p.y <= g.y2) return r2 <= g.RadiusSquared(p.y);
    return false;
}

}  // namespace nsc::shapes
