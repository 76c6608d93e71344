#include "renderer/shapes/quadrics.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/roots.h"

namespace nsc::shapes {

namespace {

inline void Push(LocalHit* out, int& n, int maxHits, double t, const glm::dvec3& normal,
                 const glm::dvec2& uv = glm::dvec2(0.0)) {
    if (n < maxHits) out[n++] = LocalHit{t, normal, glm::dvec3(0.0), uv};
}

// Any unit vector perpendicular to a (for the cone's local frame).
glm::dvec3 Perpendicular(const glm::dvec3& a) {
    glm::dvec3 helper = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(a, helper));
}

}  // namespace

// ---- sphere ----

Bounds3 SphereShape::ObjectBounds() const {
    double r = std::abs(radius_);
    return Bounds3(center_ - glm::dvec3(r), center_ + glm::dvec3(r));
}

int SphereShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    glm::dvec3 oc = ray.origin - center_;
    double a = glm::dot(ray.direction, ray.direction);
    if (a == 0.0) return 0;
    double b = glm::dot(oc, ray.direction);
    // Discriminant from the distance of the centre to the ray (pbrt-v4): no cancellation
    // between |oc|^2 and r^2 when the ray starts far away.
    glm::dvec3 f = oc - (b / a) * ray.direction;
    double r2 = radius_ * radius_;
    double disc = r2 - glm::dot(f, f);
    if (disc < 0.0) return 0;
    double root = std::sqrt(a * disc);
    double q = (b < 0) ? -b + root : -b - root;
    double c = glm::dot(oc, oc) - r2;
    double t0 = q / a, t1 = (q != 0.0) ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    int n = 0;
    for (double t : {t0, t1}) {
        if (t > tMin && t < tMax) {
            glm::dvec3 p = ray.At(t) - center_;
            glm::dvec3 d = p / radius_;
            double u = std::atan2(d.z, d.x) / (2 * M_PI);
            double v = std::acos(std::clamp(d.y, -1.0, 1.0)) / M_PI;
            Push(out, n, maxHits, t, p, {u < 0 ? u + 1 : u, v});
        }
        if (t0 == t1) break;
    }
    return n;
}

bool SphereShape::Inside(const glm::dvec3& p) const {
    glm::dvec3 d = p - center_;
    return glm::dot(d, d) < radius_ * radius_;
}

// ---- box ----

int BoxShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    double tNear = -math::kInfinity, tFar = math::kInfinity;
    int axisNear = -1, axisFar = -1;
    double signNear = 0, signFar = 0;
    for (int a = 0; a < 3; ++a) {
        double d = ray.direction[a];
        if (d == 0.0) {
            if (ray.origin[a] < box_.min[a] || ray.origin[a] > box_.max[a]) return 0;
            continue;
        }
        double t0 = (box_.min[a] - ray.origin[a]) / d;
        double t1 = (box_.max[a] - ray.origin[a]) / d;
        double s0 = -1, s1 = 1;  // outward normal sign of the face at t0, t1
        if (t0 > t1) { std::swap(t0, t1); std::swap(s0, s1); }
        if (t0 > tNear) { tNear = t0; axisNear = a; signNear = s0; }
        if (t1 < tFar) { tFar = t1; axisFar = a; signFar = s1; }
    }
    if (tNear > tFar) return 0;
    int n = 0;
    if (axisNear >= 0 && tNear > tMin && tNear < tMax) {
        glm::dvec3 nrm(0.0);
        nrm[axisNear] = signNear;
        Push(out, n, maxHits, tNear, nrm);
    }
    if (axisFar >= 0 && tFar > tMin && tFar < tMax && tFar != tNear) {
        glm::dvec3 nrm(0.0);
        nrm[axisFar] = signFar;
        Push(out, n, maxHits, tFar, nrm);
    }
    return n;
}

bool BoxShape::Inside(const glm::dvec3& p) const {
    return p.x > box_.min.x && p.x < box_.max.x && p.y > box_.min.y && p.y < box_.max.y &&
           p.z > box_.min.z && p.z < box_.max.z;
}

// ---- plane ----

PlaneShape::PlaneShape(const glm::dvec3& normal, double distance) {
    double len = glm::length(normal);
    // POV-Ray normalises the plane normal and scales the distance with it.
    normal_ = len > 0 ? normal / len : glm::dvec3(0, 1, 0);
    distance_ = len > 0 ? distance : 0.0;
}

Bounds3 PlaneShape::ObjectBounds() const {
    return Bounds3(glm::dvec3(-math::kInfinity), glm::dvec3(math::kInfinity));
}

int PlaneShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    double denom = glm::dot(normal_, ray.direction);
    if (denom == 0.0) return 0;
    double t = (distance_ - glm::dot(normal_, ray.origin)) / denom;
    int n = 0;
    if (t > tMin && t < tMax) Push(out, n, maxHits, t, normal_);
    return n;
}

bool PlaneShape::Inside(const glm::dvec3& p) const { return glm::dot(normal_, p) < distance_; }

// ---- cone and cylinder ----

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
        Push(out, n, maxHits, t, nrm, {angle < 0 ? angle + 1 : angle, h / length_});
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
            Push(out, n, maxHits, t, end == 0 ? -axis_ : axis_, {0.0, double(end)});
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

// ---- torus ----

Bounds3 TorusShape::ObjectBounds() const {
    double R = std::abs(major_), r = std::abs(minor_);
    return Bounds3(glm::dvec3(-(R + r), -r, -(R + r)), glm::dvec3(R + r, r, R + r));
}

int TorusShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    double R = std::abs(major_), r = std::abs(minor_);
    double dlen = glm::length(ray.direction);
    if (dlen == 0 || r == 0) return 0;
    glm::dvec3 d = ray.direction / dlen;
    // Move the origin to the point of the ray nearest the torus centre: coordinates become
    // small (well-conditioned quartic) and the cubic term vanishes.
    double s0 = -glm::dot(ray.origin, d);
    glm::dvec3 o = ray.origin + s0 * d;
    double c0 = glm::dot(o, o);
    double bound = R + r;
    if (c0 > bound * bound) return 0;
    // Only the chord inside the bounding sphere can hold roots.
    double half = std::sqrt(bound * bound - c0) * (1 + 1e-9);
    double lo = std::max(-half, tMin * dlen - s0);
    double hi = std::min(half, tMax * dlen - s0);
    if (!(lo <= hi)) return 0;
    double K = c0 + R * R - r * r;
    double R4 = 4 * R * R;
    double coeffs[5] = {K * K - R4 * (o.x * o.x + o.z * o.z),
                        -2 * R4 * (o.x * d.x + o.z * d.z),
                        2 * K - R4 * (d.x * d.x + d.z * d.z),
                        0.0,
                        1.0};
    double roots[4];
    int nr = math::SolvePolynomial(coeffs, lo, hi, roots);
    int n = 0;
    for (int i = 0; i < nr; ++i) {
        double t = (roots[i] + s0) / dlen;
        if (!(t > tMin && t < tMax)) continue;
        glm::dvec3 p = o + roots[i] * d;
        double rho = std::sqrt(p.x * p.x + p.z * p.z);
        glm::dvec3 ring = rho > 0 ? glm::dvec3(p.x, 0, p.z) * (R / rho) : glm::dvec3(R, 0, 0);
        glm::dvec3 nrm = p - ring;
        double u = std::atan2(p.z, p.x) / (2 * M_PI);
        double v = std::atan2(p.y, rho - R) / (2 * M_PI);
        Push(out, n, maxHits, t, nrm, {u < 0 ? u + 1 : u, v < 0 ? v + 1 : v});
    }
    return n;
}

bool TorusShape::Inside(const glm::dvec3& p) const {
    double R = std::abs(major_), r = std::abs(minor_);
    double rho = std::sqrt(p.x * p.x + p.z * p.z) - R;
    return rho * rho + p.y * p.y < r * r;
}

}  // namespace nsc::shapes
