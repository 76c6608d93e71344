#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/math/rng.h"
#include "renderer/shapes/prism.h"

using namespace nsc;
using namespace nsc::shapes;
using scene::SplineKind;
using Sweep = scene::Prism::Sweep;

namespace {

scene::Prism MakePrism(SplineKind kind, Sweep sweep, double h1, double h2,
                       std::vector<glm::dvec2> points, std::vector<std::uint32_t> segments,
                       bool open = false) {
    scene::Prism p;
    p.spline = kind;
    p.sweep = sweep;
    p.height1 = h1;
    p.height2 = h2;
    p.points = std::move(points);
    p.segments = std::move(segments);
    p.open = open;
    return p;
}

// A crossing of `shape` at distance `t` (within 1e-7) along the ray, or null.
const LocalHit* HitAt(const LocalHit* hits, int n, double t) {
    for (int i = 0; i < n; ++i)
        if (std::abs(hits[i].t - t) < 1e-7) return &hits[i];
    return nullptr;
}

glm::dvec3 RandomUnit(math::Rng& rng) {
    for (;;) {
        glm::dvec3 v(rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1);
        const double l = glm::length(v);
        if (l > 1e-2 && l <= 1) return v / l;
    }
}

// Samples points on the prism's side (piece, u, height), shoots rays at them from random
// directions and checks the crossing is found there with the analytic normal.
void CheckSide(const scene::Prism& p, int samples) {
    const auto shape = PrismShape::Create(p);
    const std::vector<SplineSegment> segments = PrismSegments(p);
    REQUIRE(!segments.empty());
    math::Rng rng(7);
    LocalHit hits[64];
    for (int i = 0; i < samples; ++i) {
        const SplineSegment& g =
            segments[static_cast<std::size_t>(rng.Uniform() * segments.size())];
        const double u = 0.02 + 0.96 * rng.Uniform();
        const double h = p.height1 + (0.05 + 0.9 * rng.Uniform()) * (p.height2 - p.height1);
        const glm::dvec2 at = g.At(u), slope = g.Slope(u);
        const double scale = p.sweep == Sweep::Conic ? h : 1.0;
        const glm::dvec3 q(at.x * scale, h, at.y * scale);
        glm::dvec3 n(slope.y, 0, -slope.x);
        if (p.sweep == Sweep::Conic) n.y = -(q.x * n.x + q.z * n.z) / q.y;
        n = glm::normalize(n);
        glm::dvec3 dir = RandomUnit(rng);
        if (std::abs(glm::dot(dir, n)) < 0.1) continue;  // grazing: the side is found, inexactly
        const math::Ray ray{q + 3.0 * dir, -dir};
        const int count = shape->Hits(ray, 0, math::kInfinity, hits, 64);
        const LocalHit* hit = HitAt(hits, count, 3.0);
        REQUIRE(hit != nullptr);
        REQUIRE(std::abs(glm::dot(glm::normalize(hit->n), n)) == Approx(1).margin(1e-9));
        REQUIRE(glm::dot(glm::normalize(hit->n), n) > 0);
    }
}

}  // namespace

TEST_CASE("Prism: a linear square's sides, caps, open and inside", "[shapes][prism]") {
    const auto p = MakePrism(SplineKind::Linear, Sweep::Linear, 0, 2,
                             {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}}, {0, 1, 2, 3});
    const auto shape = PrismShape::Create(p);
    LocalHit hit;
    REQUIRE(shape->Nearest(math::Ray{{0, 1, -5}, {0, 0, 1}}, 0, math::kInfinity, &hit));
    REQUIRE(hit.t == Approx(4));
    REQUIRE(glm::normalize(hit.n).z == Approx(-1));  // (z', 0, -x') of the edge along +x
    REQUIRE(shape->Nearest(math::Ray{{0.3, 5, 0.2}, {0, -2, 0}}, 0, math::kInfinity, &hit));
    REQUIRE(hit.t == Approx(1.5));
    REQUIRE(hit.n == glm::dvec3(0, 1, 0));
    LocalHit hits[8];
    REQUIRE(shape->Hits(math::Ray{{0.3, 5, 0.2}, {0, -1, 0}}, 0, math::kInfinity, hits, 8) == 2);
    for (int i = 0; i < 2; ++i) REQUIRE(hits[i].n == glm::dvec3(0, 1, 0));  // POV-Ray's base too
    REQUIRE(shape->Inside({0.5, 1, 0.5}));
    REQUIRE_FALSE(shape->Inside({1.5, 1, 0.5}));
    REQUIRE_FALSE(shape->Inside({0.5, 2, 0.5}));  // the top's plane is outside, as in POV-Ray
    REQUIRE(shape->Inside({0.5, 0, 0.5}));
    const Bounds3 b = shape->ObjectBounds();
    REQUIRE(b.min == glm::dvec3(-1, 0, -1));
    REQUIRE(b.max == glm::dvec3(1, 2, 1));

    const auto open = PrismShape::Create(
        MakePrism(SplineKind::Linear, Sweep::Linear, 0, 2, p.points, p.segments, true));
    REQUIRE_FALSE(open->Nearest(math::Ray{{0.3, 5, 0.2}, {0, -1, 0}}, 0, math::kInfinity, &hit));
    REQUIRE(open->Inside({0.5, 1, 0.5}));
}

TEST_CASE("Prism: two sub-polygons make a hole (even-odd)", "[shapes][prism]") {
    // An outer square and an inner one, each closed by repeating its first point.
    const auto p = MakePrism(SplineKind::Linear, Sweep::Linear, 0, 1,
                             {{-2, -2},
                              {2, -2},
                              {2, 2},
                              {-2, 2},
                              {-2, -2},
                              {-1, -1},
                              {1, -1},
                              {1, 1},
                              {-1, 1},
                              {-1, -1}},
                             {0, 1, 2, 3, 5, 6, 7, 8});
    const auto shape = PrismShape::Create(p);
    REQUIRE_FALSE(shape->Inside({0, 0.5, 0}));
    REQUIRE(shape->Inside({1.5, 0.5, 0}));
    LocalHit hit;
    REQUIRE_FALSE(shape->Nearest(math::Ray{{0.1, 5, 0.2}, {0, -1, 0}}, 0, math::kInfinity, &hit));
    REQUIRE(shape->Nearest(math::Ray{{-5, 0.5, 0.1}, {1, 0, 0}}, 0, math::kInfinity, &hit));
    REQUIRE(hit.t == Approx(3));
    LocalHit hits[8];
    REQUIRE(shape->Hits(math::Ray{{-5, 0.5, 0.1}, {1, 0, 0}}, 0, math::kInfinity, hits, 8) == 4);
}

TEST_CASE("Prism: a conic sweep is the cross-section scaled by the height", "[shapes][prism]") {
    const auto p = MakePrism(SplineKind::Linear, Sweep::Conic, 0.25, 1,
                             {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}}, {0, 1, 2, 3});
    const auto shape = PrismShape::Create(p);
    REQUIRE(shape->Inside({0.4, 0.5, 0}));
    REQUIRE_FALSE(shape->Inside({0.6, 0.5, 0}));
    REQUIRE_FALSE(shape->Inside({0.1, 0.2, 0}));  // below height1
    LocalHit hit;
    REQUIRE(shape->Nearest(math::Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, math::kInfinity, &hit));
    REQUIRE(hit.t == Approx(4.5));
    REQUIRE(shape->Nearest(math::Ray{{0.9, 5, 0}, {0, -1, 0}}, 0, math::kInfinity, &hit));
    REQUIRE(hit.t == Approx(4));  // the top cap, |x| <= 1 there
    const Bounds3 b = shape->ObjectBounds();
    REQUIRE(b.min == glm::dvec3(-1, 0.25, -1));
    REQUIRE(b.max == glm::dvec3(1, 1, 1));
}

TEST_CASE("Prism: every spline type and both sweeps, sampled", "[shapes][prism]") {
    const std::vector<glm::dvec2> square{{-1, -1}, {1, -1}, {1.2, 1}, {-1, 1.3}, {-1, -1}};
    CheckSide(MakePrism(SplineKind::Linear, Sweep::Linear, -1, 2, square, {0, 1, 2, 3}), 300);
    CheckSide(MakePrism(SplineKind::Linear, Sweep::Conic, 0.5, 2, square, {0, 1, 2, 3}), 300);
    // Quadratic: a control point, then the closed curve.
    const std::vector<glm::dvec2> quad{{-1, 0}, {0, -1}, {1, 0}, {0, 1.5}, {-1, 0.2}, {0, -1}};
    CheckSide(MakePrism(SplineKind::Quadratic, Sweep::Linear, 0, 1, quad, {0, 1, 2, 3}), 300);
    CheckSide(MakePrism(SplineKind::Quadratic, Sweep::Conic, 0.5, 1.5, quad, {0, 1, 2, 3}), 300);
    // Cubic: a control point, the closed curve, a control point.
    const std::vector<glm::dvec2> cubic{{-1, 0},   {0, -1}, {1, 0}, {0, 1.5},
                                        {-1, 0.2}, {0, -1}, {1, 0}};
    CheckSide(MakePrism(SplineKind::Cubic, Sweep::Linear, 0, 1, cubic, {0, 1, 2, 3}), 300);
    CheckSide(MakePrism(SplineKind::Cubic, Sweep::Conic, 1, 2, cubic, {0, 1, 2, 3}), 300);
    // Bezier: two pieces of four control points, the second ending where the first starts.
    const std::vector<glm::dvec2> bezier{{-1, 0}, {-1, -1.5}, {1, -1.5}, {1, 0},
                                         {1, 0},  {1, 2},     {-1, 1},   {-1, 0}};
    const auto bp = MakePrism(SplineKind::Bezier, Sweep::Linear, 0, 1, bezier, {0, 4});
    CheckSide(bp, 300);
    CheckSide(MakePrism(SplineKind::Bezier, Sweep::Conic, 0.5, 1, bezier, {0, 4}), 300);
    // POV-Ray's Bezier piece runs from its last control point to its first.
    const std::vector<SplineSegment> segments = PrismSegments(bp);
    REQUIRE(segments[0].At(0) == glm::dvec2(1, 0));
    REQUIRE(segments[0].At(1) == glm::dvec2(-1, 0));
    const auto shape = PrismShape::Create(bp);
    REQUIRE(shape->Inside({0, 0.5, 0.1}));  // (at z = 0 the ray towards +x meets a joint twice)
    REQUIRE_FALSE(shape->Inside({0, 0.5, -1.3}));
}

TEST_CASE("Prism: nothing to draw, and a ray along the sides", "[shapes][prism]") {
    const auto none = PrismShape::Create(MakePrism(SplineKind::Quadratic, Sweep::Linear, 0, 1,
                                                   {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1, 0}}, {}));
    LocalHit hit;
    REQUIRE_FALSE(none->Nearest(math::Ray{{0.5, 5, 0.5}, {0, -1, 0}}, 0, math::kInfinity, &hit));
    REQUIRE_FALSE(none->Inside({0.5, 0.5, 0.5}));
    // Straight up a side wall: the caps are met, the wall is not.
    const auto p =
        PrismShape::Create(MakePrism(SplineKind::Linear, Sweep::Linear, 0, 2,
                                     {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}}, {0, 1, 2, 3}));
    LocalHit hits[8];
    REQUIRE(p->Hits(math::Ray{{0.5, -1, 0.5}, {0, 1, 0}}, 0, math::kInfinity, hits, 8) == 2);
}
