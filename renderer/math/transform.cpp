#include "renderer/math/transform.h"

#include <cmath>

#include <glm/matrix.hpp>

namespace nsc::math {

Transform::Transform(const glm::dmat4& m) : m_(m) {
    double det = glm::determinant(m);
    valid_ = std::isfinite(det) && det != 0.0;
    inv_ = valid_ ? glm::inverse(m) : glm::dmat4(1.0);
    identity_ = (m == glm::dmat4(1.0));
}

Bounds3 Transform::operator()(const Bounds3& b) const {
    if (b.Empty()) return b;
    if (!b.Finite()) return Bounds3(glm::dvec3(-kInfinity), glm::dvec3(kInfinity));
    Bounds3 out;
    for (int i = 0; i < 8; ++i) out.Extend(Point(b.Corner(i)));
    return out;
}

}  // namespace nsc::math
