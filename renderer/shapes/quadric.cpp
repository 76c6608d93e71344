#include "renderer/shapes/quadric.h"

#include <cmath>

namespace nsc::shapes {

std::unique_ptr<Shape> QuadricShape::Create(const scene::Quadric& s) {
    return std::make_unique<QuadricShape>(s);
}

QuadricShape::QuadricShape(const scene::Quadric& s)
    : q_(s.square.x, 0.5 * s.mixed.x, 0.5 * s.mixed.y,   // column x
         0.5 * s.mixed.x, s.square.y, 0.5 * s.mixed.z,   // column y
         0.5 * s.mixed.y, 0.5 * s.mixed.z, s.square.z),  // column z
      l_(0.5 * s.linear),
      j_(s.constant) {}

Bounds3 QuadricShape::ObjectBounds() const {
    return Bounds3(glm::dvec3(-math::kInfinity), glm::dvec3(math::kInfinity));
}

double QuadricShape::Value(const glm::dvec3& p) const {
    return glm::dot(p, q_ * p) + 2.0 * glm::dot(l_, p) + j_;
}

glm::dvec3 QuadricShape::Gradient(const glm::dvec3& p) const {
    return 2.0 * (q_ * p + l_);
}

int QuadricShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    // f(o + t d) = a t^2 + 2 b t + c.
    const glm::dvec3 qd = q_ * ray.direction;
    const double a = glm::dot(ray.direction, qd);
    const double b = glm::dot(ray.origin, qd) + glm::dot(l_, ray.direction);
    const double c = Value(ray.origin);
    double roots[2];
    int count = 0;
    if (a != 0.0) {
        // A tangent ray (no real or a double root) misses, as in POV-Ray.
        const double disc = b * b - a * c;
        if (!(disc > 0.0)) return 0;
        // The root away from cancellation first, the other from the product of the roots.
        const double q = -(b + std::copysign(std::sqrt(disc), b));
        roots[count++] = q / a;
        if (q != 0.0) roots[count++] = c / q;
    } else if (b != 0.0) {
        roots[count++] = -0.5 * c / b;  // no quadratic term along the ray: one crossing
    }
    int n = 0;
    for (int i = 0; i < count; ++i) {
        const double t = roots[i];
        if (!(t > tMin && t < tMax)) continue;
        glm::dvec3 g = Gradient(ray.origin + t * ray.direction);
        // Where the gradient vanishes (a cone's apex) the normal is undefined; POV-Ray uses +x.
        if (g == glm::dvec3(0.0)) g = glm::dvec3(1, 0, 0);
        PushHit(out, n, maxHits, t, g);
    }
    return n;
}

bool QuadricShape::Inside(const glm::dvec3& p) const {
    return Value(p) <= 0.0;
}

}  // namespace nsc::shapes
