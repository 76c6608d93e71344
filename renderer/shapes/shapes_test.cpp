#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/math/rng.h"
#include "renderer/shapes/box.h"
#include "renderer/shapes/cone.h"
#include "renderer/shapes/lathe.h"
#include "renderer/shapes/mesh.h"
#include "renderer/shapes/plane.h"
#include "renderer/shapes/quadric.h"
#include "renderer/shapes/shape_test_support.h"
#include "renderer/shapes/sphere.h"
#include "renderer/shapes/text.h"
#include "renderer/shapes/torus.h"
#include "renderer/shapes/triangle.h"

using namespace nsc;
using namespace nsc::shapes;
using math::Rng;

namespace {

using testing::RandomUnit;

struct SurfaceSample {
    glm::dvec3 p, n;  // object space, n unit outward
};

glm::dmat4 RandomTransform(Rng& rng) {
    glm::dvec3 t(rng.Uniform() * 10 - 5, rng.Uniform() * 10 - 5, rng.Uniform() * 10 - 5);
    glm::dvec3 s(0.3 + 2 * rng.Uniform(), 0.3 + 2 * rng.Uniform(), 0.3 + 2 * rng.Uniform());
    return glm::translate(glm::dmat4(1.0), t) *
           glm::rotate(glm::dmat4(1.0), rng.Uniform() * 6.28, RandomUnit(rng)) *
           glm::scale(glm::dmat4(1.0), s);
}

// Shoots rays from outside at sampled surface points; checks the hit is found at the point
// with the right normal, and that inside/outside flip across the surface.
void CheckShape(const std::function<std::unique_ptr<Shape>(Rng&)>& make,
                const std::function<SurfaceSample(Rng&)>& sample, bool convex, bool solid,
                int seeds = 500) {
    static const Material material;
    int checked = 0;
    for (int seed = 0; seed < seeds; ++seed) {
        Rng rng(seed);
        auto shape = make(rng);
        SurfaceSample s = sample(rng);
        glm::dmat4 m = (seed % 2) ? RandomTransform(rng) : glm::dmat4(1.0);
        math::Transform xf(m);
        TransformedPrimitive prim(std::move(shape), xf, &material, 3, false);
        glm::dvec3 wp = xf.Point(s.p);
        glm::dvec3 wn = glm::normalize(xf.Normal(s.n));
        // Direction toward the surface from the outside half-space.
        glm::dvec3 d = RandomUnit(rng);
        if (glm::dot(d, wn) > 0) d = -d;
        if (glm::dot(d, wn) > -0.05) continue;  // too grazing to be a fair test
        double dist = 1 + 10 * rng.Uniform();
        math::Ray ray{wp - dist * d, d * (0.5 + rng.Uniform())};
        double tExpected = dist / glm::length(ray.direction);
        std::vector<SurfaceHit> all;
        prim.IntersectAll(ray, 0, math::kInfinity, all);
        bool foundAtPoint = false;
        for (const auto& h : all) {
            if (std::abs(h.t - tExpected) < 1e-7 * (1 + tExpected)) {
                foundAtPoint = true;
                REQUIRE(glm::length(h.p - wp) < 1e-6 * (1 + math::MaxAbs(wp)));
                REQUIRE(glm::dot(h.ng, wn) == Approx(1.0).margin(1e-6));
                REQUIRE(h.objectIndex == 3);
                REQUIRE(h.material == &material);
            }
        }
        INFO("seed " << seed);
        REQUIRE(foundAtPoint);
        SurfaceHit nearest;
        REQUIRE(prim.Intersect(ray, 0, math::kInfinity, &nearest));
        REQUIRE(nearest.t <= tExpected * (1 + 1e-9) + 1e-9);
        if (convex) REQUIRE(nearest.t == Approx(tExpected).epsilon(1e-7));
        // tMax just before the point excludes it.
        SurfaceHit h2;
        if (convex) REQUIRE_FALSE(prim.Intersect(ray, 0, tExpected * (1 - 1e-6), &h2));
        if (solid) {
            double eps = 1e-4;
            REQUIRE(prim.Inside(wp - eps * wn));
            REQUIRE_FALSE(prim.Inside(wp + eps * wn));
        }
        ++checked;
    }
    REQUIRE(checked > seeds / 4);
}

}  // namespace

TEST_CASE("Sphere: rays at sampled surface points hit them", "[shapes]") {
    glm::dvec3 c(0.5, -1, 2);
    double r = 1.5;
    CheckShape([&](Rng&) { return std::make_unique<SphereShape>(c, r); },
               [&](Rng& rng) {
                   glm::dvec3 n = RandomUnit(rng);
                   return SurfaceSample{c + r * n, n};
               },
               true, true);
}

TEST_CASE("Box: rays at sampled surface points hit them", "[shapes]") {
    glm::dvec3 lo(-1, -0.5, 0), hi(2, 1, 3);
    CheckShape([&](Rng&) { return std::make_unique<BoxShape>(hi, lo); },
               [&](Rng& rng) {
                   int face = static_cast<int>(rng.Uniform() * 6);
                   int axis = face / 2;
                   glm::dvec3 p(lo.x + (hi.x - lo.x) * (0.02 + 0.96 * rng.Uniform()),
                                lo.y + (hi.y - lo.y) * (0.02 + 0.96 * rng.Uniform()),
                                lo.z + (hi.z - lo.z) * (0.02 + 0.96 * rng.Uniform()));
                   glm::dvec3 n(0.0);
                   p[axis] = (face % 2) ? hi[axis] : lo[axis];
                   n[axis] = (face % 2) ? 1 : -1;
                   return SurfaceSample{p, n};
               },
               true, true);
}

TEST_CASE("Cylinder and cone: lateral surface and caps", "[shapes]") {
    glm::dvec3 base(0.2, -1, 0.3), cap(1, 2, -0.5);
    glm::dvec3 axis = glm::normalize(cap - base);
    double len = glm::length(cap - base);
    glm::dvec3 ex = glm::normalize(glm::cross(axis, glm::dvec3(1, 0, 0))),
               ey = glm::cross(axis, ex);
    for (double r1 : {0.7, 0.2, 0.0}) {
        double r0 = 0.7;
        double k = (r1 - r0) / len;
        auto sampler = [&](Rng& rng) {
            double which = rng.Uniform();
            double phi = rng.Uniform() * 2 * M_PI;
            glm::dvec3 radial = std::cos(phi) * ex + std::sin(phi) * ey;
            if (which < 0.6) {
                double h = len * (0.02 + 0.96 * rng.Uniform());
                double r = r0 + k * h;
                return SurfaceSample{base + h * axis + r * radial,
                                     glm::normalize(radial - k * axis)};
            }
            double rr = std::sqrt(rng.Uniform()) * 0.95;
            if (which < 0.8 || r1 == 0) return SurfaceSample{base + rr * r0 * radial, -axis};
            return SurfaceSample{cap + rr * r1 * radial, axis};
        };
        CheckShape([&](Rng&) { return std::make_unique<ConeShape>(base, r0, cap, r1, false); },
                   sampler, true, true);
    }
    // An open cylinder has no caps: a ray along the axis passes through.
    ConeShape open(glm::dvec3(0), 1, glm::dvec3(0, 2, 0), 1, true);
    LocalHit hits[8];
    REQUIRE(open.Hits(math::Ray{{0, -5, 0}, {0, 1, 0}}, 0, math::kInfinity, hits, 8) == 0);
    ConeShape closed(glm::dvec3(0), 1, glm::dvec3(0, 2, 0), 1, false);
    REQUIRE(closed.Hits(math::Ray{{0, -5, 0}, {0, 1, 0}}, 0, math::kInfinity, hits, 8) == 2);
}

TEST_CASE("Torus: sampled points, four crossings and inside", "[shapes]") {
    double R = 2, r = 0.5;
    CheckShape([&](Rng&) { return std::make_unique<TorusShape>(R, r); },
               [&](Rng& rng) {
                   double theta = rng.Uniform() * 2 * M_PI, phi = rng.Uniform() * 2 * M_PI;
                   glm::dvec3 ring(R * std::cos(theta), 0, R * std::sin(theta));
                   glm::dvec3 n(std::cos(phi) * std::cos(theta), std::sin(phi),
                                std::cos(phi) * std::sin(theta));
                   return SurfaceSample{ring + r * n, n};
               },
               false, true, 1000);
    TorusShape torus(R, r);
    LocalHit hits[8];
    // Along the x axis: crossings at +-2.5 and +-1.5.
    int n = torus.Hits(math::Ray{{-10, 0, 0}, {1, 0, 0}}, 0, math::kInfinity, hits, 8);
    REQUIRE(n == 4);
    std::vector<double> ts;
    for (int i = 0; i < n; ++i) ts.push_back(hits[i].t);
    std::sort(ts.begin(), ts.end());
    REQUIRE(ts[0] == Approx(7.5));
    REQUIRE(ts[1] == Approx(8.5));
    REQUIRE(ts[2] == Approx(11.5));
    REQUIRE(ts[3] == Approx(12.5));
    // Far away and huge: the shifted-origin quartic stays accurate.
    n = torus.Hits(math::Ray{{-1e6, 0, 0}, {1, 0, 0}}, 0, math::kInfinity, hits, 8);
    REQUIRE(n == 4);
    double tmin = 1e300;
    for (int i = 0; i < n; ++i) tmin = std::min(tmin, hits[i].t);
    REQUIRE(tmin == Approx(1e6 - 2.5).epsilon(1e-12));
    REQUIRE(torus.Hits(math::Ray{{0, 5, 0}, {0, -1, 0}}, 0, math::kInfinity, hits, 8) ==
            0);  // the hole
}

TEST_CASE("Lathe: every spline type's sampled surface points, normals and inside", "[shapes]") {
    using Spline = scene::Lathe::Spline;
    // Closed profiles from the axis back to it, counter-clockwise in (r, y): normals point out.
    const scene::Lathe profiles[] = {
        {Spline::Linear, {{0, 0}, {1.5, 0.2}, {1, 2}, {0.4, 3}, {0, 3}}, false},
        {Spline::Quadratic, {{0.3, -1}, {0, 0}, {1, 0.3}, {1.2, 1.2}, {0.5, 2}, {0, 3.1}}, true},
        {Spline::Cubic,
         {{0, -1}, {0, 0}, {1, 0.1}, {1.2, 1}, {0.5, 2}, {0.8, 3}, {0, 3.5}, {-0.3, 4}},
         false},
        {Spline::Bezier,
         {{0, 0}, {1, 0}, {1.5, 1}, {1, 2}, {1, 2}, {0.5, 2.5}, {0.8, 3.5}, {0, 4}},
         false},
    };
    for (const scene::Lathe& lathe : profiles) {
        const std::vector<LatheSegment> segments = LatheSegments(lathe);
        REQUIRE(!segments.empty());
        CheckShape([&](Rng&) { return LatheShape::Create(lathe); },
                   [&](Rng& rng) {
                       const LatheSegment& g =
                           segments[static_cast<std::size_t>(rng.Uniform() * segments.size())];
                       const double u = 0.02 + 0.96 * rng.Uniform();
                       const double theta = rng.Uniform() * 2 * M_PI;
                       const glm::dvec2 at = g.At(u), slope = g.Slope(u);
                       const glm::dvec3 radial(std::cos(theta), 0, std::sin(theta));
                       return SurfaceSample{
                           radial * at.x + glm::dvec3(0, at.y, 0),
                           glm::normalize(radial * slope.y - glm::dvec3(0, slope.x, 0))};
                   },
                   false, true, 600);
    }
}

TEST_CASE("Lathe: rays along the axis, horizontal rays and a grazed rim", "[shapes]") {
    using Spline = scene::Lathe::Spline;
    const auto lathe =
        LatheShape::Create({Spline::Linear, {{0, 0}, {1.5, 0.2}, {1, 2}, {0.4, 3}, {0, 3}}, false});
    LocalHit hits[Shape::kMaxHits];
    // Up the axis: the bottom pole (t = 5) and the flat top (t = 8), both with normal +y.
    int n = lathe->Hits(math::Ray{{0, -5, 0}, {0, 1, 0}}, 0, math::kInfinity, hits, 8);
    std::vector<double> ts;
    for (int i = 0; i < n; ++i) ts.push_back(hits[i].t);
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end(),
                         [](double a, double b) { return std::abs(a - b) < 1e-9; }),
             ts.end());
    REQUIRE(ts.size() == 2);
    REQUIRE(ts[0] == Approx(5));
    REQUIRE(ts[1] == Approx(8));
    LocalHit nearest;
    REQUIRE(lathe->Nearest(math::Ray{{0, 10, 0}, {0, -2, 0}}, 0, math::kInfinity, &nearest));
    REQUIRE(nearest.t == Approx(3.5));
    REQUIRE(glm::normalize(nearest.n).y == Approx(1));
    // Parallel to the axis off it, through the slanted top: r = 0.2 at y = 3.
    REQUIRE(lathe->Nearest(math::Ray{{0.2, 10, 0}, {0, -1, 0}}, 0, math::kInfinity, &nearest));
    REQUIRE(nearest.t == Approx(7));
    // Horizontal through the middle: r(y = 1) on the slanted side, both ways.
    REQUIRE(lathe->Nearest(math::Ray{{-5, 1.1, 0}, {1, 0, 0}}, 0, math::kInfinity, &nearest));
    const double r = 1.5 - 0.5 * (1.1 - 0.2) / 1.8;
    REQUIRE(nearest.t == Approx(5 - r).epsilon(1e-12));
    REQUIRE(lathe->Hits(math::Ray{{-5, 1.1, 0}, {1, 0, 0}}, 0, math::kInfinity, hits, 8) == 2);

    // A cusp: the rim r = 1 at y = 1 between two cones. Rays tangent to the rim touch it only
    // there; just inside they cross twice, just outside not at all.
    const auto rim = LatheShape::Create({Spline::Linear, {{0, 0}, {1, 1}, {0, 2}}, false});
    n = rim->Hits(math::Ray{{1, 1, -5}, {0, 0, 1}}, 0, math::kInfinity, hits, 8);
    for (int i = 0; i < n; ++i) REQUIRE(hits[i].t == Approx(5).margin(1e-6));
    n = rim->Hits(math::Ray{{0.999, 1, -5}, {0, 0, 1}}, 0, math::kInfinity, hits, 8);
    REQUIRE(n >= 2);
    for (int i = 0; i < n; ++i)
        REQUIRE(std::abs(hits[i].t - 5) == Approx(std::sqrt(1 - 0.999 * 0.999)));
    REQUIRE(rim->Hits(math::Ray{{1.001, 1, -5}, {0, 0, 1}}, 0, math::kInfinity, hits, 8) == 0);
    // Tilted through the rim point: a crossing there.
    REQUIRE(rim->Nearest(math::Ray{{1, 1, 0}, {0.7, -0.2, 0.1}}, -10, math::kInfinity, &nearest));
    REQUIRE(rim->Inside({0.5, 0.9, 0}));
    REQUIRE_FALSE(rim->Inside({0.5, 1.6, 0}));
    REQUIRE_FALSE(rim->Inside({1.01, 1, 0}));
    // POV-Ray's box: the largest radius all round, the profile's heights.
    const Bounds3 b = rim->ObjectBounds();
    REQUIRE(b.min == glm::dvec3(-1, 0, -1));
    REQUIRE(b.max == glm::dvec3(1, 2, 1));
}

TEST_CASE("Triangles and meshes", "[shapes]") {
    glm::dvec3 a(0, 0, 0), b(2, 0, 0.5), c(0.3, 1.5, -0.2);
    // POV-Ray's orientation of a triangle's normal: (a - b) x (c - b), i.e. (c - a) x (b - a).
    glm::dvec3 n = glm::normalize(glm::cross(c - a, b - a));
    auto sampler = [&](Rng& rng) {
        double u = rng.Uniform(), v = rng.Uniform();
        if (u + v > 1) {
            u = 1 - u;
            v = 1 - v;
        }
        return SurfaceSample{a + u * (b - a) + v * (c - a), n};
    };
    CheckShape([&](Rng&) { return std::make_unique<TriangleShape>(a, b, c); }, sampler, true,
               false);
    // A mesh of many random triangles agrees with testing each triangle alone.
    Rng rng(99);
    std::vector<glm::dvec3> verts;
    std::vector<std::uint32_t> idx;
    for (int i = 0; i < 300; ++i) {
        glm::dvec3 o(rng.Uniform() * 10, rng.Uniform() * 10, rng.Uniform() * 10);
        for (int k = 0; k < 3; ++k) {
            verts.push_back(o + RandomUnit(rng));
            idx.push_back(static_cast<std::uint32_t>(verts.size() - 1));
        }
    }
    MeshShape mesh(verts, {}, idx);
    REQUIRE(mesh.TriangleCount() == 300);
    for (int i = 0; i < 500; ++i) {
        math::Ray ray{{rng.Uniform() * 10, rng.Uniform() * 10, -5},
                      glm::normalize(glm::dvec3(rng.Uniform() - 0.5, rng.Uniform() - 0.5, 1))};
        double best = math::kInfinity;
        for (int t = 0; t < 300; ++t) {
            double tt, b1, b2;
            if (IntersectTriangle(ray, verts[3 * t], verts[3 * t + 1], verts[3 * t + 2], 0, best,
                                  &tt, &b1, &b2))
                best = tt;
        }
        LocalHit h;
        bool found = mesh.Nearest(ray, 0, math::kInfinity, &h);
        REQUIRE(found == (best < math::kInfinity));
        if (found) REQUIRE(h.t == best);
    }
    // Smooth triangle: the shading normal blends the vertex normals.
    TriangleShape smooth(a, b, c, n, n, glm::normalize(n + glm::dvec3(0.5, 0, 0)));
    LocalHit hits[8];
    glm::dvec3 target = a + 0.2 * (b - a) + 0.2 * (c - a);
    REQUIRE(smooth.Hits(math::Ray{target + n, -n}, 0, math::kInfinity, hits, 8) == 1);
    REQUIRE(glm::length(hits[0].ns) == Approx(1));
    REQUIRE(glm::dot(hits[0].ns, n) < 0.99999);
}

TEST_CASE("Plane: unbounded, inside below the normal", "[shapes]") {
    PlaneShape plane(glm::dvec3(0, 2, 0), 1);  // y = 1 (normal is normalised, distance kept)
    REQUIRE_FALSE(plane.ObjectBounds().Finite());
    LocalHit hits[8];
    REQUIRE(plane.Hits(math::Ray{{0, 5, 0}, {0, -1, 0}}, 0, math::kInfinity, hits, 8) == 1);
    REQUIRE(hits[0].t == Approx(4));
    REQUIRE(plane.Inside({0, 0.5, 0}));
    REQUIRE_FALSE(plane.Inside({0, 1.5, 0}));
    REQUIRE(plane.Hits(math::Ray{{0, 5, 0}, {1, 0, 0}}, 0, math::kInfinity, hits, 8) == 0);
}

TEST_CASE("Inverse flips inside and normals", "[shapes]") {
    static const Material material;
    TransformedPrimitive sphere(std::make_unique<SphereShape>(glm::dvec3(0), 1), math::Transform(),
                                &material, 0, true);
    REQUIRE_FALSE(sphere.Inside({0, 0, 0}));
    REQUIRE(sphere.Inside({0, 0, 2}));
    SurfaceHit h;
    REQUIRE(sphere.Intersect(math::Ray{{0, 0, -5}, {0, 0, 1}}, 0, math::kInfinity, &h));
    REQUIRE(h.ng.z == Approx(1));  // out of the inverted solid = into the sphere
    REQUIRE(sphere.Bounded());     // its crossings are on the sphere
    REQUIRE_FALSE(sphere.SolidBounds().Finite());
}

TEST_CASE("Quadric: an ellipsoid's sampled surface points are hit with its normals", "[shapes]") {
    const glm::dvec3 radii(1.5, 0.7, 1.1);
    const glm::dvec3 d(1 / (radii.x * radii.x), 1 / (radii.y * radii.y), 1 / (radii.z * radii.z));
    scene::Quadric q;
    q.square = d;
    q.constant = -1;
    CheckShape([&](Rng&) { return QuadricShape::Create(q); },
               [&](Rng& rng) {
                   const glm::dvec3 u = RandomUnit(rng);
                   const glm::dvec3 p = u * radii;
                   return SurfaceSample{p, glm::normalize(p * d)};
               },
               true, true);
}

TEST_CASE("Quadric: a rotated hyperboloid (mixed and linear terms) is hit where it is",
          "[shapes]") {
    // x^2 + y^2 - z^2 - 1 = 0 (one sheet), turned and moved.
    const glm::dmat3 R(glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, 2, -0.5))));
    const glm::dvec3 t(0.4, -0.3, 1.2);
    const scene::Quadric q = shapes::testing::PlacedQuadric({1, 1, -1}, -1, R, t);
    QuadricShape shape(q);
    CheckShape([&](Rng&) { return QuadricShape::Create(q); },
               [&](Rng& rng) {
                   const double u = rng.Uniform() * 2 * M_PI, v = rng.Uniform() * 2 - 1;
                   const glm::dvec3 local(std::cosh(v) * std::cos(u), std::cosh(v) * std::sin(u),
                                          std::sinh(v));
                   const glm::dvec3 p = R * local + t;
                   REQUIRE(std::abs(shape.Value(p)) < 1e-9);
                   return SurfaceSample{p, glm::normalize(shape.Gradient(p))};
               },
               false, true);
}

TEST_CASE("Quadric: the linear case, a tangent ray, and the apex of a cone", "[shapes]") {
    // Paraboloid z = x^2 + y^2: along z the quadratic term vanishes and one root remains.
    scene::Quadric paraboloid;
    paraboloid.square = {1, 1, 0};
    paraboloid.linear = {0, 0, -1};
    paraboloid.constant = 0;
    QuadricShape p(paraboloid);
    LocalHit hits[Shape::kMaxHits];
    const math::Ray up{{0.3, 0.2, -5}, {0, 0, 2}};
    REQUIRE(p.Hits(up, 0, math::kInfinity, hits, Shape::kMaxHits) == 1);
    CHECK(hits[0].t == Approx((0.13 + 5) / 2));
    CHECK(glm::dot(glm::normalize(hits[0].n), glm::normalize(glm::dvec3(0.6, 0.4, -1))) ==
          Approx(1.0));
    CHECK(p.Inside({0, 0, 1}));
    CHECK_FALSE(p.Inside({2, 0, 1}));

    // The unit sphere as a quadric: a ray touching it at (1, 0, 0) misses, as in POV-Ray.
    scene::Quadric sphere;
    sphere.square = {1, 1, 1};
    sphere.constant = -1;
    QuadricShape s(sphere);
    CHECK(s.Hits(math::Ray{{1, -5, 0}, {0, 1, 0}}, 0, math::kInfinity, hits, Shape::kMaxHits) == 0);
    REQUIRE(s.Hits(math::Ray{{0.5, -5, 0}, {0, 1, 0}}, 0, math::kInfinity, hits, Shape::kMaxHits) ==
            2);
    CHECK(std::min(hits[0].t, hits[1].t) == Approx(5 - std::sqrt(0.75)));
    CHECK(std::max(hits[0].t, hits[1].t) == Approx(5 + std::sqrt(0.75)));
    CHECK(s.Inside({0, 0, 0}));
    CHECK(s.Inside({1, 0, 0}));  // on the surface counts as inside (POV-Ray's <= 0)

    // The cone x^2 + y^2 - z^2 = 0: a ray along its axis beside the apex crosses both nappes,
    // with normals of the gradient's sense; a ray through the apex meets a double root and
    // misses like a tangent one, and the gradient at the apex vanishes.
    scene::Quadric cone;
    cone.square = {1, 1, -1};
    cone.constant = 0;
    QuadricShape c(cone);
    REQUIRE(c.Hits(math::Ray{{0.5, 0, -2}, {0, 0, 1}}, 0, math::kInfinity, hits, Shape::kMaxHits) ==
            2);
    for (int i = 0; i < 2; ++i) {
        const double z = -2 + hits[i].t;
        CHECK(std::abs(z) == Approx(0.5));
        CHECK(glm::dot(glm::normalize(hits[i].n), glm::normalize(glm::dvec3(1, 0, -2 * z))) ==
              Approx(1.0));
    }
    CHECK(c.Hits(math::Ray{{0, 0, -2}, {0, 0, 1}}, 0, math::kInfinity, hits, Shape::kMaxHits) == 0);
    CHECK(c.Gradient({0, 0, 0}) == glm::dvec3(0.0));
}

namespace {

// One glyph: a ring whose outside is four quadratic arcs through (±1, 0) and (0, ±1) (control
// points at the corners, clockwise as TrueType draws outer contours) and whose hole is the
// square |x|, |y| < 0.3 (counter-clockwise lines); extruded to z = 0.4.
scene::Text RingGlyph() {
    scene::Text t;
    t.thickness = 0.4;
    scene::Text::Glyph g;
    const glm::dvec2 on[4] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
    const glm::dvec2 control[4] = {{1, 1}, {1, -1}, {-1, -1}, {-1, 1}};
    for (int i = 0; i < 4; ++i) g.segments.push_back({on[i], control[i], on[(i + 1) % 4], true});
    const glm::dvec2 hole[4] = {{-0.3, -0.3}, {0.3, -0.3}, {0.3, 0.3}, {-0.3, 0.3}};
    for (int i = 0; i < 4; ++i)
        g.segments.push_back({hole[i], glm::dvec2(0), hole[(i + 1) % 4], false});
    g.boxMin = glm::dvec2(-1);
    g.boxMax = glm::dvec2(1);
    t.glyphs.push_back(g);
    return t;
}

}  // namespace

TEST_CASE("Text: caps, curved and straight walls hit with outward normals", "[shapes]") {
    const scene::Text ring = RingGlyph();
    CheckShape(
        [&](Rng&) { return TextShape::Create(ring); },
        [&](Rng& rng) {
            const double which = rng.Uniform();
            const double z = ring.thickness * (0.02 + 0.96 * rng.Uniform());
            if (which < 0.3) {  // a cap, between the hole and the outside
                const double phi = rng.Uniform() * 2 * M_PI;
                const double r = 0.45 + 0.5 * rng.Uniform();
                const bool top = rng.Uniform() < 0.5;
                return SurfaceSample{
                    glm::dvec3(r * std::cos(phi), r * std::sin(phi), top ? 0.4 : 0.0),
                    glm::dvec3(0, 0, top ? 1 : -1)};
            }
            const double s = 0.05 + 0.9 * rng.Uniform();
            const int k = static_cast<int>(rng.Uniform() * 4) % 4;
            const scene::Text::Segment& seg = ring.glyphs[0].segments[which < 0.7 ? k : 4 + k];
            glm::dvec2 p, tangent;
            if (seg.curved) {
                p = (1 - s) * (1 - s) * seg.from + 2 * s * (1 - s) * seg.control + s * s * seg.to;
                tangent = 2 * (1 - s) * (seg.control - seg.from) + 2 * s * (seg.to - seg.control);
            } else {
                p = seg.from + s * (seg.to - seg.from);
                tangent = seg.to - seg.from;
            }
            glm::dvec2 n = glm::normalize(glm::dvec2(tangent.y, -tangent.x));
            // Outward: away from the centre on the outside, toward it in the hole.
            if ((glm::dot(n, p) > 0) != seg.curved) n = -n;
            return SurfaceSample{glm::dvec3(p, z), glm::dvec3(n, 0)};
        },
        false, true);
}

TEST_CASE("Text: rays along z, inside, the box and more crossings than room", "[shapes]") {
    const scene::Text ring = RingGlyph();
    TextShape shape(ring);
    LocalHit hit;
    // Along z through the solid: the two caps only.
    REQUIRE(shape.Nearest(Ray{glm::dvec3(0.6, 0.1, -1), glm::dvec3(0, 0, 1)}, 0, 10, &hit));
    REQUIRE(hit.t == Approx(1.0));
    REQUIRE(hit.n.z < 0);
    LocalHit hits[8];
    REQUIRE(shape.Hits(Ray{glm::dvec3(0.6, 0.1, -1), glm::dvec3(0, 0, 1)}, 0, 10, hits, 8) == 2);
    // Along z through the hole, and outside: nothing.
    REQUIRE_FALSE(shape.Nearest(Ray{glm::dvec3(0, 0, -1), glm::dvec3(0, 0, 1)}, 0, 10, &hit));
    REQUIRE_FALSE(shape.Nearest(Ray{glm::dvec3(1.2, 0, -1), glm::dvec3(0, 0, 1)}, 0, 10, &hit));
    // Along x in the middle of the thickness: out wall, hole, hole, out wall.
    REQUIRE(shape.Hits(Ray{glm::dvec3(-3, 0.05, 0.2), glm::dvec3(1, 0, 0)}, 0, 10, hits, 8) == 4);
    REQUIRE(shape.Nearest(Ray{glm::dvec3(-3, 0.05, 0.2), glm::dvec3(1, 0, 0)}, 0, 10, &hit));
    REQUIRE(hit.t == Approx(2.0).margin(1e-3));
    REQUIRE(hit.n.x < 0);
    // With room for one crossing, the nearest is kept.
    REQUIRE(shape.Hits(Ray{glm::dvec3(-3, 0.05, 0.2), glm::dvec3(1, 0, 0)}, 0, 10, hits, 1) == 1);
    REQUIRE(hits[0].t == Approx(hit.t));
    REQUIRE(shape.Inside(glm::dvec3(0.6, 0, 0.2)));
    REQUIRE_FALSE(shape.Inside(glm::dvec3(0, 0, 0.2)));    // the hole
    REQUIRE_FALSE(shape.Inside(glm::dvec3(0.6, 0, 0.5)));  // above the top cap
    REQUIRE_FALSE(shape.Inside(glm::dvec3(1.1, 0, 0.2)));
    const Bounds3 b = shape.ObjectBounds();
    REQUIRE(b.min.z == Approx(-1e-6));
    REQUIRE(b.max.z == Approx(0.4 + 1e-6));
    REQUIRE(b.max.x == 1);
}
