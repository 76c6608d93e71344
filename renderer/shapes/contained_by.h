// The box or sphere an isosurface or a parametric is cut to: its span along a ray as POV-Ray's
// container computes it (the search for the surface runs only inside it), its normals (an
// isosurface draws the container where its function is inside), and what it holds.
#pragma once

#include "renderer/math/ray.h"
#include "renderer/scene/description.h"

namespace nsc::shapes {

struct ContainerSpan {
    double t1 = 0, t2 = 0;        ///< where the ray enters and leaves (t1 may be below 0: a sphere)
    glm::dvec3 n1{0.0}, n2{0.0};  ///< the outward normals there (zero where a box starts at 0)
};

/// POV-Ray's Box::Intersect (the span from t = 0 on) or Sphere::Intersect (both roots).
bool IntersectContainer(const scene::ContainedBy& c, const math::Ray& ray, ContainerSpan& span);
bool InsideContainer(const scene::ContainedBy& c, const glm::dvec3& p);
math::Bounds3 ContainerBounds(const scene::ContainedBy& c);

}  // namespace nsc::shapes
