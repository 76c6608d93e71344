// sphere_sweep: the linear hull's cone and spheres, the union's boundary (a ray from inside,
// a piece inside another), the splines' pieces on POV-Ray's curves; mesh: inside_vector,
// uv_vectors, the faces' own textures and their corners' textures.
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/math/rng.h"
#include "renderer/shapes/mesh.h"
#include "renderer/shapes/sphere_sweep.h"

using namespace nsc;
using namespace nsc::shapes;

TEST_CASE("SphereSweep: a linear segment is the hull of its spheres", "[shapes][sphere_sweep]") {
    const SphereSweepShape s({glm::dvec4(-1, 0, 0, 0.5), glm::dvec4(1, 0, 0, 0.25)});
    LocalHit hits[Shape::kMaxHits];
    // Down onto the cone at x = 0: the tangent line's height there.
    const double nx = 0.25 / 2, nr = std::sqrt(1 - nx * nx);
    const Ray down{glm::dvec3(0, 5, 0), glm::dvec3(0, -1, 0)};
    REQUIRE(s.Hits(down, 0, 1e30, hits, Shape::kMaxHits) == 2);
    const double top = 5 - std::min(hits[0].t, hits[1].t);
    CHECK(top == Approx((0.5 - nx * 1) / nr).epsilon(1e-12));
    // Along the axis: the far sides of the two spheres.
    const Ray along{glm::dvec3(-5, 0, 0), glm::dvec3(1, 0, 0)};
    REQUIRE(s.Hits(along, 0, 1e30, hits, Shape::kMaxHits) == 2);
    CHECK(std::min(hits[0].t, hits[1].t) == Approx(3.5));
    CHECK(std::max(hits[0].t, hits[1].t) == Approx(6.25));
    // From inside: only the way out.
    const Ray out{glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1)};
    REQUIRE(s.Hits(out, 0, 1e30, hits, Shape::kMaxHits) == 1);
    CHECK(glm::normalize(hits[0].n).z > 0.99);
    CHECK(s.Inside({0.9, 0.2, 0}));
    CHECK_FALSE(s.Inside({1.3, 0, 0}));
}

TEST_CASE("SphereSweep: the union shows no inner surface", "[shapes][sphere_sweep]") {
    // A small sphere inside its neighbours' hulls, and a bend.
    const SphereSweepShape s({glm::dvec4(-2, 0, 0, 0.6), glm::dvec4(-1, 0.2, 0, 0.1),
                              glm::dvec4(0, 0, 0, 0.6), glm::dvec4(1, 1, 0, 0.3)});
    math::Rng rng(11);
    int crossings = 0;
    for (int i = 0; i < 400; ++i) {
        const glm::dvec3 target(rng.Uniform() * 3 - 2, rng.Uniform() * 1.4 - 0.4,
                                rng.Uniform() * 1.2 - 0.6);
        glm::dvec3 d(rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1);
        if (glm::length(d) < 0.1) continue;
        d = glm::normalize(d);
        const Ray ray{target - 6.0 * d, d};
        LocalHit hits[Shape::kMaxHits];
        const int n = s.Hits(ray, 0, 1e30, hits, Shape::kMaxHits);
        INFO("ray " << i);
        REQUIRE(n % 2 == 0);
        for (int k = 0; k < n; ++k) {
            const glm::dvec3 p = ray.At(hits[k].t);
            const glm::dvec3 nrm = glm::normalize(hits[k].n);
            CHECK(s.Inside(p - 1e-7 * nrm));
            CHECK_FALSE(s.Inside(p + 1e-7 * nrm));
            ++crossings;
        }
    }
    CHECK(crossings > 100);
}

TEST_CASE("SphereSweep: the splines' pieces lie on POV-Ray's curves", "[shapes][sphere_sweep]") {
    scene::SphereSweep s;
    s.spheres = {glm::dvec4(-2, 0, 0, 0.1), glm::dvec4(-1, 1, 0, 0.2), glm::dvec4(1, 1, 0, 0.3),
                 glm::dvec4(2, 0, 0, 0.4)};
    s.spline = scene::SphereSweep::Spline::Cubic;
    std::vector<glm::dvec4> c = SphereSweepShape::SampleSpline(s);
    REQUIRE(c.size() == SphereSweepShape::kPiecesPerSegment + 1);
    // Catmull-Rom passes through the inner control spheres.
    CHECK(glm::length(c.front() - s.spheres[1]) < 1e-12);
    CHECK(glm::length(c.back() - s.spheres[2]) < 1e-12);
    s.spline = scene::SphereSweep::Spline::BSpline;
    c = SphereSweepShape::SampleSpline(s);
    // The uniform B-spline starts at (P0 + 4 P1 + P2) / 6.
    const glm::dvec4 start = (s.spheres[0] + 4.0 * s.spheres[1] + s.spheres[2]) / 6.0;
    CHECK(glm::length(c.front() - start) < 1e-12);
}

TEST_CASE("Mesh: inside_vector, uv_vectors and face textures", "[shapes][mesh]") {
    // A closed tetrahedron.
    const std::vector<glm::dvec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::vector<std::uint32_t> idx = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    MeshShape open(v, {}, idx);
    CHECK_FALSE(open.Inside({0.1, 0.1, 0.1}));
    MeshShape solid(v, {}, idx, {{0, 0}, {1, 0}, {0, 1}, {1, 1}});
    solid.SetInsideVector({0.3, 0.5, 0.8});
    CHECK(solid.Inside({0.1, 0.1, 0.1}));
    CHECK_FALSE(solid.Inside({0.5, 0.5, 0.5}));
    CHECK_FALSE(solid.Inside({-0.1, 0.1, 0.1}));
    solid.SetFaceTextures({-1, 0, 1, -1});
    // Down onto the face (1, 2, 3) from above: its (u, v) blends the corners', its texture 1...
    LocalHit hit;
    const Ray down{glm::dvec3(0.2, 0.2, 5), glm::dvec3(0, 0, -1)};
    REQUIRE(solid.Nearest(down, 0, 1e30, &hit));
    CHECK(hit.t == Approx(5 - 0.6));
    // The point (0.2, 0.2, 0.6) is 0.2 v1 + 0.2 v2 + 0.6 v3.
    CHECK(hit.uv.x == Approx(0.2 * 1 + 0.6 * 1));
    CHECK(hit.uv.y == Approx(0.2 * 1 + 0.6 * 1));
    CHECK(hit.part == -1);  // the fourth face has none
    const Ray side{glm::dvec3(0.2, -5, 0.2), glm::dvec3(0, 1, 0)};
    REQUIRE(solid.Nearest(side, 0, 1e30, &hit));
    CHECK(hit.part == 0);  // the face (0, 1, 3) in the plane y = 0
}

TEST_CASE("SphereSweep: spheres of radius zero", "[shapes][sphere_sweep]") {
    // A cone from a point: the tip is the sweep's end; normals stay finite.
    const SphereSweepShape s({glm::dvec4(0, 0, 0, 0), glm::dvec4(2, 0, 0, 0.5)});
    LocalHit hits[Shape::kMaxHits];
    const Ray along{glm::dvec3(-5, 0, 0), glm::dvec3(1, 0, 0)};
    const int n = s.Hits(along, 0, 1e30, hits, Shape::kMaxHits);
    for (int k = 0; k < n; ++k) CHECK(std::isfinite(glm::length(hits[k].n)));
    const Ray across{glm::dvec3(1, 5, 0), glm::dvec3(0, -1, 0)};
    REQUIRE(s.Hits(across, 0, 1e30, hits, Shape::kMaxHits) == 2);
    CHECK(s.Inside({1, 0, 0}));
    CHECK_FALSE(s.Inside({-0.01, 0, 0}));
}

TEST_CASE("Mesh: a face's corner textures and their weights", "[shapes][mesh]") {
    // Two faces: (0, 1, 2) with corners of textures 0, 1, 2; (1, 3, 2) of texture 1 alone.
    const std::vector<glm::dvec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    MeshShape mesh(v, {}, {0, 1, 2, 1, 3, 2});
    mesh.SetFaceTextures({0, 1});
    mesh.SetCornerTextures({0, 1, 2, 1, 1, 1});
    LocalHit hit;
    REQUIRE(mesh.Nearest(Ray{glm::dvec3(0.2, 0.3, -5), glm::dvec3(0, 0, 1)}, 0, 1e30, &hit));
    CHECK(hit.part == 0);
    CHECK(hit.cornerPart[0] == 0);
    CHECK(hit.cornerPart[1] == 1);
    CHECK(hit.cornerPart[2] == 2);
    // (0.2, 0.3) = 0.5 v0 + 0.2 v1 + 0.3 v2: POV-Ray's weights are the barycentrics.
    CHECK(hit.cornerWeight.x == Approx(0.5));
    CHECK(hit.cornerWeight.y == Approx(0.2));
    CHECK(hit.cornerWeight.z == Approx(0.3));
    REQUIRE(mesh.Nearest(Ray{glm::dvec3(0.8, 0.7, -5), glm::dvec3(0, 0, 1)}, 0, 1e30, &hit));
    CHECK(hit.part == 1);
    CHECK(hit.cornerPart[0] == -1);  // one texture: not mixed
    // No face mixing: nothing reported.
    MeshShape plain(v, {}, {0, 1, 2, 1, 3, 2});
    plain.SetCornerTextures({0, 0, 0, 1, 1, 1});
    REQUIRE(plain.Nearest(Ray{glm::dvec3(0.2, 0.3, -5), glm::dvec3(0, 0, 1)}, 0, 1e30, &hit));
    CHECK(hit.cornerPart[0] == -1);
}
