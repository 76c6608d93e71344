// The spindle of a spindle torus: the inner, lemon-shaped part of a torus whose tube radius
// exceeds its major radius, cut to a band of heights. POV-Ray's ovus joins its two spheres
// with one and its lemon is one.
//
// Design note. The surface is (h + a)^2 + (y - c)^2 = r^2 with h the distance from the y axis:
// the circle of radius r about the point at distance a on the far side of the axis, turned
// about it. Squared out, it is the torus (h - a)^2 + (y - c)^2 = r^2 as well: the quartic of
// the torus has both as roots (the "apple" beside the "lemon"), and each root is given to the
// branch whose equation it satisfies better. When a is zero both branches are one sphere, and
// the quartic's roots are double: a sphere is solved then, as POV-Ray does.
#pragma once

#include <glm/vec3.hpp>

namespace nsc::shapes {

struct Spindle {
    double a = 0;           ///< the distance of the circle's centre beyond the axis (>= 0)
    double c = 0;           ///< the height of the circle's centre
    double r = 1;           ///< the circle's radius (> a)
    double y0 = 0, y1 = 1;  ///< the band of heights kept

    /// The crossings of the line o + s d (|d| = 1) with the spindle in the band, s in (lo, hi):
    /// their s and outward normals (unit); returns their count (at most 4).
    int Crossings(const glm::dvec3& o, const glm::dvec3& d, double lo, double hi, double* s,
                  glm::dvec3* normals) const;
    /// Inside the spindle's solid and within the band (open bounds).
    bool Inside(const glm::dvec3& p) const;
    /// The outward normal at a point of the surface.
    glm::dvec3 Normal(const glm::dvec3& p) const;
    /// The largest distance from the axis within the band.
    double MaxRadius() const;
};

}  // namespace nsc::shapes
