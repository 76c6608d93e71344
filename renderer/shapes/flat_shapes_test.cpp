#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/shapes/disc.h"
#include "renderer/shapes/polygon.h"

using namespace nsc;
using namespace nsc::shapes;

TEST_CASE("Disc: the ring, its hole, its edges and the half-space inside", "[shapes][disc]") {
    const scene::Disc d{{1, 2, 3}, glm::normalize(glm::dvec3(0, 1, 1)), 2, 0.5};
    const auto shape = DiscShape::Create(d);
    LocalHit hit;
    const glm::dvec3 n = d.normal, side = glm::dvec3(1, 0, 0);
    REQUIRE(shape->Nearest(math::Ray{d.center + side + 5.0 * n, -n}, 0, math::kInfinity, &hit));
    REQUIRE(hit.t == Approx(5));
    REQUIRE(glm::length(hit.n - n) < 1e-15);
    // In the hole, beyond the rim, on both edges, parallel to the plane.
    REQUIRE_FALSE(
        shape->Nearest(math::Ray{d.center + 0.4 * side + 5.0 * n, -n}, 0, math::kInfinity, &hit));
    REQUIRE_FALSE(
        shape->Nearest(math::Ray{d.center + 2.01 * side + 5.0 * n, -n}, 0, math::kInfinity, &hit));
    REQUIRE(
        shape->Nearest(math::Ray{d.center + 1.999 * side + 5.0 * n, -n}, 0, math::kInfinity, &hit));
    REQUIRE(
        shape->Nearest(math::Ray{d.center + 0.501 * side - 5.0 * n, n}, 0, math::kInfinity, &hit));
    REQUIRE(glm::length(hit.n - n) < 1e-15);  // the same normal from behind
    REQUIRE_FALSE(shape->Nearest(math::Ray{d.center + n * 1e-3 - 5.0 * side, side}, 0,
                                 math::kInfinity, &hit));
    REQUIRE(shape->Inside(d.center - 0.1 * n + 10.0 * side));
    REQUIRE_FALSE(shape->Inside(d.center + 0.1 * n));
    const Bounds3 b = shape->ObjectBounds();
    REQUIRE(b.min.x == Approx(-1));
    REQUIRE(b.max.x == Approx(3));
    REQUIRE(b.max.y - b.min.y == Approx(2 * (2 * std::sqrt(0.5) + 1e-3 * std::sqrt(0.5))));
}

TEST_CASE("Polygon: sub-polygons, the even-odd rule and POV-Ray's edges", "[shapes][polygon]") {
    // A square with a square hole: two closed sub-polygons one after the other.
    const std::vector<glm::dvec2> ring{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0},
                                       {1, 1}, {3, 1}, {3, 3}, {1, 3}, {1, 1}};
    REQUIRE(InPolygon(ring, 0.5, 2));
    REQUIRE_FALSE(InPolygon(ring, 2, 2));
    REQUIRE_FALSE(InPolygon(ring, 5, 2));
    REQUIRE(InPolygon(ring, 3.5, 3.5));
    // Overlapping squares: the overlap is outside.
    const std::vector<glm::dvec2> overlap{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0},
                                          {1, 1}, {3, 1}, {3, 3}, {1, 3}, {1, 1}};
    REQUIRE_FALSE(InPolygon(overlap, 1.5, 1.5));
    REQUIRE(InPolygon(overlap, 0.5, 0.5));
    REQUIRE(InPolygon(overlap, 2.5, 2.5));

    scene::Polygon p;
    p.origin = {0, 0, 1};
    p.axisU = {1, 0, 0};
    p.axisV = {0, 1, 0};
    p.points = ring;
    const auto shape = PolygonShape::Create(p);
    LocalHit hit;
    REQUIRE(shape->Nearest(math::Ray{{0.5, 2, -4}, {0, 0, 2}}, 0, math::kInfinity, &hit));
    REQUIRE(hit.t == Approx(2.5));
    REQUIRE(hit.n == glm::dvec3(0, 0, 1));
    REQUIRE_FALSE(shape->Nearest(math::Ray{{2, 2, -4}, {0, 0, 1}}, 0, math::kInfinity, &hit));
    REQUIRE_FALSE(shape->Nearest(math::Ray{{0.5, 2, 1}, {1, 0, 0}}, 0, math::kInfinity, &hit));
    REQUIRE_FALSE(shape->Inside({0.5, 2, 1}));
    const Bounds3 b = shape->ObjectBounds();
    REQUIRE(b.min == glm::dvec3(0, 0, 1));
    REQUIRE(b.max == glm::dvec3(4, 4, 1));
}
