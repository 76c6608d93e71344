// Exact rational primitives built as NURBS surfaces (The NURBS Book A7.1 circle, A8.1
// revolution), the same nets the stdlib macros emit.
//
// Design note. Tests, the validation tools and the methods' own tests need exact reference
// surfaces whose true shape is known (a sphere is at its radius everywhere), so they are built
// once here rather than typed into each test. Conventions, shared with stdlib/nurbs_shapes.inc:
// the revolution axis is +y (POV-Ray's up), u runs around the axis starting at +x towards -z,
// v runs along the profile, and Su x Sv points outwards for a profile that rises in y on its
// outer side (sphere: south to north; torus: profile circle counter-clockwise in the x-y plane).
#pragma once

#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/nurbs/surface.h"

namespace nsc::nurbs {

/// \brief A NURBS profile curve in the x-y plane: (x, y, 0, w) points, Euclidean with weight.
struct ProfileCurve {
    int order = 3;
    std::vector<double> knots;
    std::vector<glm::dvec4> points;
};

/// The full unit circle as 9 rational quadratic points (x, y) with weights 1, sqrt(2)/2, ...
/// and knots {0,0,0,1/4,1/4,1/2,1/2,3/4,3/4,1,1,1}, counter-clockwise from (1, 0).
ProfileCurve UnitCircle();

/// \brief Revolves a profile (x = distance from the axis, y = height) a full turn about +y.
/// The u direction is the 9-point circle, v the profile; w_ij = w_i * w_j.
Surface Revolve(const ProfileCurve& profile);

/// \brief Exact sphere, 9 x 5 net, orders <3, 3>, centred at `center`.
Surface MakeSphere(double radius, glm::dvec3 center = glm::dvec3(0));

/// \brief Exact torus about the y axis (POV-Ray's torus), 9 x 9 net, orders <3, 3>.
Surface MakeTorus(double major, double minor);

}  // namespace nsc::nurbs
