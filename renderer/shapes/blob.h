// POV-Ray's blob: the surface where the summed density of spheres and cylinders of influence
// equals a threshold.
//
// Design note. As POV-Ray, each component becomes elements whose density is a quartic in the
// distance along a ray: a sphere (an ellipsoid once transformed), and a cylinder's body and its
// two hemispherical ends. Along a ray the elements' spheres (cylinders) of influence cut it into
// intervals in which the same elements act, so the density there is one quartic; an interval
// whose Bernstein coefficients all have one sign has no root and is skipped, the others are
// solved by math::PolynomialRoots (renderer/math/polynomial_roots.h) on the interval moved to
// [0, 1]. POV-Ray's tolerances are kept (a crossing nearer than 1e-2 is the surface the ray
// leaves; inside is density above threshold - 1e-6), so silhouettes match its; its closed-form
// quartic, which loses roots of rays grazing the surface, is not.
#pragma once

#include <memory>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "renderer/math/polynomial_roots.h"
#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class BlobShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Blob& s);
    explicit BlobShape(const scene::Blob& s);
    Bounds3 ObjectBounds() const override { return bounds_; }
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const override;
    bool Inside(const glm::dvec3& p) const override;

    /// The summed density at an object-space point.
    double Density(const glm::dvec3& p) const;
    /// POV-Ray's normal: the sum of the elements' outward gradients (+x where it vanishes).
    glm::dvec3 Normal(const glm::dvec3& p) const;

  private:
    enum class Kind { Sphere, BaseHemisphere, ApexHemisphere, CylinderBody };
    struct Element {
        Kind kind = Kind::Sphere;
        bool transformed = false;         ///< false: element space is the blob's
        glm::dmat4 elementFromBlob{1.0};  ///< with `transformed`
        glm::dmat3 normalToBlob{1.0};     ///< transpose of elementFromBlob's linear part
        glm::dvec3 center{0};             ///< Sphere
        double len = 0;                   ///< cylinder: the axis length (along +z)
        double rad2 = 1;                  ///< the radius of influence, squared
        double c0 = 0, c1 = 0, c2 = 0;    ///< density c0 d^4 + c1 d^2 + c2 within it
    };
    struct Event {
        double bound;
        int element;
        bool entering;
    };

    double ElementField(const Element& e, const glm::dvec3& p) const;
    /// The interval (in blob-space distance along the unit direction D) of the element's
    /// influence; false when the ray misses it.
    bool Influence(const Element& e, const glm::dvec3& P, const glm::dvec3& D, double mindist,
                   double* tmin, double* tmax) const;
    /// The crossings in order, calling `emit(t)` for each until it returns false.
    template <class Emit>
    void Crossings(const Ray& ray, double tMin, double tMax, Emit emit) const;

    std::vector<Element> elements_;
    double threshold_ = 1;
    math::RootMethod method_ = math::RootMethod::Auto;
    Bounds3 bounds_;
};

}  // namespace nsc::shapes
