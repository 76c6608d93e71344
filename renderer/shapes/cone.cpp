#include "renderer/shapes/cone.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/roots.h"

namespace nsc::shapes {

namespace {

// Any unit vector perpendicular to a (for the cone's local frame).
glm::dvec3 Perpendicular(const glm::dvec3& a) {
    glm::dvec3 helper = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(a, helper));
}

}  // namespace

std::unique_ptr<Shape> ConeShape::Create(const scene::Cone& s) {
    return std::make_unique<ConeShape>(s.base, s.baseRadius, s.cap, s.capRadius, s.open);
}

std::unique_ptr<Shape> ConeShape::Create(const scene::Cylinder& s) {
    return std::make_unique<ConeShape>(s.base, s.radius, s.cap, s.radius, s.open);
}

ConeShape::ConeShape(const glm::dvec3& base, double baseRadius, const glm::dvec3& cap,
                     double capRadius, bool open)
    : base_(base), r0_(std::abs(baseRadius)), r1_(std::abs(capRadius)), open_(open) {
    glm::dvec3 d = cap - base;
    length_ = glm::length(d);
    valid_ = length_ > 0 && std::isfinite(length_);
    axis_ = valid_ ? d / length_ : glm::dvec3(0, 1, 0);
    ex_ = Perpendicular(axis_);
    ey_ = glm::cross(axis_, ex_);
}

Bounds3 ConeShape::ObjectBounds() const {
    if (!valid_) return Bounds3();
    // Each end disc is bounded by centre +- r * sqrt(1 - axis_i^2) per axis.
    glm::dvec3 e(std::sqrt(std::max(0.0, 1 - axis_.x * axis_.x)),
                 std::sqrt(std::max(0.0, 1 - axis_.y * axis_.y)),
                 std::sqrt(std::max(0.0, 1 - axis_.z * axis_.z)));
    glm::dvec3 cap = base_ + axis_ * length_;
    Bounds3 b(base_ - e * r0_, base_ + e * r0_);
    b.Extend(Bounds3(cap - e * r1_, cap + e * r1_));
    return b;
}

int ConeShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    if (!valid_) return 0;
    // Local frame: h along the axis, (x, y) across it.
    const glm::dvec3& ex = ex_;
    const glm::dvec3& ey = ey_;
    glm::dvec3 o = ray.origin - base_;
    double ox = glm::dot(o, ex), oy = glm::dot(o, ey), oh = glm::dot(o, axis_);
    double dx = glm::dot(ray.direction, ex), dy = glm::dot(ray.direction, ey),
           dh = glm::dot(ray.direction, axis_);
    double k = (r1_ - r0_) / length_;  // radius slope
    // x^2 + y^2 = (r0 + k h)^2
    double ro = r0_ + k * oh;
    double a = dx * dx + dy * dy - k * k * dh * dh;
    double b = 2 * (ox * dx + oy * dy - ro * k * dh);
    double c = ox * ox + oy * oy - ro * ro;
    int n = 0;
    double t0, t1;
    int roots = math::SolveQuadratic(a, b, c, &t0, &t1);
    for (int i = 0; i < roots; ++i) {
        double t = i == 0 ? t0 : t1;
        if (!(t > tMin && t < tMax)) continue;
        double h = oh + t * dh;
        if (h < 0 || h > length_) continue;
        double r = r0_ + k * h;
        if (r <= 0) continue;  // the apex of a cone has no normal
        double x = ox + t * dx, y = oy + t * dy;
        // Outward normal of the lateral surface: radial part, tilted by the slope.
        glm::dvec3 radial = x * ex + y * ey;
        double rl = glm::length(radial);
        if (rl == 0) continue;
        glm::dvec3 nrm = radial / rl - k * axis_;
        double angle = std::atan2(y, x) / (2 * M_PI);
        PushHit(out, n, maxHits, t, nrm, {angle < 0 ? angle + 1 : angle, h / length_});
        if (roots == 2 && t0 == t1) break;
    }
    if (!open_ && dh != 0.0) {
        for (int end = 0; end < 2; ++end) {
            double hEnd = end == 0 ? 0.0 : length_;
            double rEnd = end == 0 ? r0_ : r1_;
            if (rEnd <= 0) continue;
            double t = (hEnd - oh) / dh;
            if (!(t > tMin && t < tMax)) continue;
            double x = ox + t * dx, y = oy + t * dy;
            if (x * x + y * y > rEnd * rEnd) continue;
            PushHit(out, n, maxHits, t, end == 0 ? -axis_ : axis_, {0.0, double(end)});
        }
    }
    return n;
}

bool ConeShape::Inside(const glm::dvec3& p) const {
    if (!valid_) return false;
    glm::dvec3 o = p - base_;
    double h = glm::dot(o, axis_);
    if (h <= 0 || h >= length_) return false;
    double r = r0_ + (r1_ - r0_) * h / length_;
    glm::dvec3 radial = o - h * axis_;
    return glm::dot(radial, radial) < r * r;
}

}  // namespace nsc::shapes
