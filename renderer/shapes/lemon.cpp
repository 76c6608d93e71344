#include "renderer/shapes/lemon.h"

#include <algorithm>
#include <cmath>

namespace nsc::shapes {

std::unique_ptr<Shape> LemonShape::Create(const scene::Lemon& s) {
    if (!(glm::length(s.apex - s.base) > 0)) return nullptr;
    return std::make_unique<LemonShape>(s);
}

double LemonShape::SmallestInnerRadius(double a, double b) {
    return std::sqrt(a * a * a * a - 2 * a * a * (b * b - 1) + (b * b + 1) * (b * b + 1)) / 2;
}

LemonShape::LemonShape(const scene::Lemon& s)
    : base_(s.base), length_(glm::length(s.apex - s.base)), open_(s.open) {
    const glm::dvec3 axis = (s.apex - s.base) / length_;
    // Any frame about the axis: the lemon is round.
    const glm::dvec3 helper = std::fabs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, axis));
    const glm::dvec3 w = glm::cross(u, axis);
    frameFrom_ = glm::transpose(glm::dmat3(u, axis, w));
    const double a = std::fabs(s.baseRadius) / length_, b = std::fabs(s.apexRadius) / length_;
    baseRadius_ = a;
    apexRadius_ = b;
    const double r = std::max(std::fabs(s.innerRadius) / length_, SmallestInnerRadius(a, b));
    // The circle through (a, 0) and (b, 1) of radius r, its centre at (x, y) with x <= 0.
    const double e = a * a - 2 * a * b + b * b + 1;
    const double f = std::sqrt(std::max(0.0, -(e - 4 * r * r) / e));
    spindle_.a = std::max(0.0, -(a + b - f) / 2);
    spindle_.c = ((b - a) * f + 1) / 2;
    spindle_.r = r;
    spindle_.y0 = 0;
    spindle_.y1 = 1;
}

Bounds3 LemonShape::ObjectBounds() const {
    const double m = std::max({spindle_.MaxRadius(), baseRadius_, apexRadius_});
    const glm::dmat3 objectFrom = glm::transpose(frameFrom_) * length_;
    Bounds3 b;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 q((corner & 1) ? m : -m, (corner & 2) ? 1 : 0, (corner & 4) ? m : -m);
        b.Extend(base_ + objectFrom * q);
    }
    return b;
}

int LemonShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    const glm::dvec3 o = ToFrame(ray.origin);
    const glm::dvec3 dir = frameFrom_ * ray.direction / length_;
    const double len = glm::length(dir);
    if (!(len > 0)) return 0;
    const glm::dvec3 d = dir / len;
    const double lo = tMin * len, hi = tMax * len;
    const glm::dmat3 objectFrom = glm::transpose(frameFrom_);
    int n = 0;
    double s[4];
    glm::dvec3 normals[4];
    const int k = spindle_.Crossings(o, d, lo, hi, s, normals);
    for (int i = 0; i < k; ++i) PushHit(out, n, maxHits, s[i] / len, objectFrom * normals[i]);
    if (!open_ && d.y != 0) {
        // The discs at both ends, out along the axis.
        for (const int end : {0, 1}) {
            const double at = (end - o.y) / d.y;
            if (!(at > lo && at < hi)) continue;
            const glm::dvec3 p = o + at * d;
            const double radius = end ? apexRadius_ : baseRadius_;
            if (p.x * p.x + p.z * p.z > radius * radius) continue;
            PushHit(out, n, maxHits, at / len, objectFrom * glm::dvec3(0, end ? 1 : -1, 0));
        }
    }
    return n;
}

bool LemonShape::Inside(const glm::dvec3& p) const {
    return spindle_.Inside(ToFrame(p));
}

}  // namespace nsc::shapes
