// Affine transforms between named frames, on GLM double matrices.
//
// Design note. A Transform keeps the matrix and its inverse together so that points, vectors
// and normals (by the inverse transpose) move both ways without re-inverting per ray. Names
// follow the frames (worldFromObject), as in pbrt.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "renderer/math/ray.h"

namespace nsc::math {

class Transform {
  public:
    Transform() = default;
    explicit Transform(const glm::dmat4& m);
    Transform(const glm::dmat4& m, const glm::dmat4& inverse) : m_(m), inv_(inverse) {}

    const glm::dmat4& Matrix() const { return m_; }
    const glm::dmat4& Inverse() const { return inv_; }
    Transform Inverted() const { return Transform(inv_, m_); }
    bool IsIdentity() const { return identity_; }
    /// False when the matrix was singular (a zero scale): such objects are not rendered.
    bool Valid() const { return valid_; }

    glm::dvec3 Point(const glm::dvec3& p) const { return glm::dvec3(m_ * glm::dvec4(p, 1.0)); }
    glm::dvec3 Vector(const glm::dvec3& v) const { return glm::dvec3(m_ * glm::dvec4(v, 0.0)); }
    /// Normals transform by the inverse transpose; the result is not normalised.
    glm::dvec3 Normal(const glm::dvec3& n) const {
        return glm::dvec3(glm::transpose(inv_) * glm::dvec4(n, 0.0));
    }
    Ray operator()(const Ray& r) const { return {Point(r.origin), Vector(r.direction)}; }
    Bounds3 operator()(const Bounds3& b) const;

  private:
    glm::dmat4 m_{1.0}, inv_{1.0};
    bool identity_ = true;
    bool valid_ = true;
};

}  // namespace nsc::math
