// POV-Ray's analytic solids in their own object space: sphere, box, plane, cylinder, cone,
// torus. Each returns every crossing with outward normals and answers inside-ness, so the
// same classes serve plain objects and CSG.
#pragma once

#include <cmath>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class SphereShape : public Shape {
  public:
    SphereShape(const glm::dvec3& center, double radius) : center_(center), radius_(std::abs(radius)) {}
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
  private:
    glm::dvec3 center_;
    double radius_;
};

class BoxShape : public Shape {
  public:
    BoxShape(const glm::dvec3& a, const glm::dvec3& b) : box_(a, b) {}
    Bounds3 ObjectBounds() const override { return box_; }
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
  private:
    Bounds3 box_;
};

/// normal·p = distance; the inside is where normal·p < distance (POV-Ray's convention).
class PlaneShape : public Shape {
  public:
    PlaneShape(const glm::dvec3& normal, double distance);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
  private:
    glm::dvec3 normal_;
    double distance_;
};

/// A truncated cone from base (radius r0) to cap (radius r1); a cylinder when r0 == r1.
/// `open` drops the end discs (the solid keeps them for inside tests, as in POV-Ray).
class ConeShape : public Shape {
  public:
    ConeShape(const glm::dvec3& base, double baseRadius, const glm::dvec3& cap, double capRadius,
              bool open);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
  private:
    glm::dvec3 base_, axis_;  // axis_: unit, from base to cap
    glm::dvec3 ex_, ey_;      // across the axis
    double length_, r0_, r1_;
    bool open_;
    bool valid_;
};

/// POV-Ray's torus: major radius in the x-z plane around the y axis.
class TorusShape : public Shape {
  public:
    TorusShape(double major, double minor) : major_(major), minor_(minor) {}
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
  private:
    double major_, minor_;
};

}  // namespace nsc::shapes
