// POV-Ray's julia_fractal: a 3-D slice of a quaternion or hypercomplex Julia set.
//
// Design note. As POV-Ray (fractal.cpp, quaternion.cpp, hypercomplex.cpp), a ray inside the
// bounding sphere marches by a lower bound of the distance to the set (the distance estimator
// of each algebra and function; at least 1/precision a step), until a step crosses between
// inside and outside; bisection to 1e-7 then finds the crossing, and the normal is the
// gradient POV-Ray's iteration derivatives give there. The estimators, step limits and the
// normals (including where POV-Ray's differ from the exact derivative: a hypercomplex `cube`
// iterates z^2, a function's normal multiplies by f rather than f') are POV-Ray's, so the same
// surface is found.
#pragma once

#include <complex>
#include <memory>

#include <glm/vec4.hpp>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class JuliaFractalShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::JuliaFractal& s);
    explicit JuliaFractalShape(const scene::JuliaFractal& s);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    /// The first crossing: the march stops there.
    bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const override;
    bool Inside(const glm::dvec3& p) const override;

    /// POV-Ray's iteration limit: deeper ones are refused by the language.
    static constexpr int kMaxIterations = 10000;

  private:
    struct Orbit;
    /// Up to maxHits crossings, in order along the ray.
    int March(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const;
    /// Iterates from p; true when it stays bounded. With `direction`, *dist receives the
    /// lower bound of the distance to the set along it (the marching step).
    /// One step of the orbit: z -> f(z) + c in the fractal's algebra.
    glm::dvec4 Step(glm::dvec4 q, const std::complex<double>& exponent) const;
    bool Iterate(const glm::dvec3& p, Orbit& orbit) const;
    bool IterateWithDistance(const glm::dvec3& p, const glm::dvec3& direction, Orbit& orbit,
                             double* dist) const;
    /// The normal from an orbit whose first `n` steps are valid.
    glm::dvec3 OrbitNormal(const Orbit& orbit, int n) const;

    scene::JuliaFractal f_;
    double step_;       ///< 1 / precision: the least step
    double exitValue_;  ///< the squared escape radius
    double radius2_;    ///< the bounding sphere's squared radius
};

}  // namespace nsc::shapes
