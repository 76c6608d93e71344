#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/math/rng.h"
#include "renderer/shapes/sor.h"

using namespace nsc;
using namespace nsc::shapes;

namespace {

glm::dvec3 RandomUnit(math::Rng& rng) {
    for (;;) {
        glm::dvec3 v(rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1);
        const double l = glm::length(v);
        if (l > 1e-2 && l <= 1) return v / l;
    }
}

}  // namespace

TEST_CASE("Sor: the pieces interpolate r^2 with the neighbours' slopes", "[shapes][sor]") {
    const scene::Sor s{{{0.5, -1}, {1, 0}, {2, 1}, {1.5, 2}, {1, 3}, {0.5, 4}}, false, false};
    const std::vector<SorSegment> segments = SorSegments(s);
    REQUIRE(segments.size() == 3);
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const SorSegment& g = segments[i];
        const glm::dvec2 p0 = s.points[i], p1 = s.points[i + 1], p2 = s.points[i + 2],
                         p3 = s.points[i + 3];
        REQUIRE(g.y1 == p1.y);
        REQUIRE(g.y2 == p2.y);
        REQUIRE(g.RadiusSquared(p1.y) == Approx(p1.x * p1.x));
        REQUIRE(g.RadiusSquared(p2.y) == Approx(p2.x * p2.x));
        const auto slope = [&](double y) { return (3 * g.a * y + 2 * g.b) * y + g.c; };
        REQUIRE(slope(p1.y) == Approx(2 * p1.x * (p2.x - p0.x) / (p2.y - p0.y)));
        REQUIRE(slope(p2.y) == Approx(2 * p2.x * (p3.x - p1.x) / (p3.y - p1.y)));
    }
}

TEST_CASE("Sor: a cylinder's side, caps, open and inside", "[shapes][sor]") {
    const scene::Sor s{{{1, -1}, {1, 0}, {1, 1}, {1, 2}}, false, false};
    const auto shape = SorShape::Create(s);
    LocalHit hit;
    REQUIRE(shape->Nearest(math::Ray{{-5, 0.5, 0}, {1, 0, 0}}, 0, math::kInfinity, &hit));
    REQUIRE(hit.t == Approx(4));
    REQUIRE(glm::normalize(hit.n).x == Approx(-1));
    REQUIRE(hit.uv.x == Approx(0.5));
    REQUIRE(hit.uv.y == Approx(0.5));
    REQUIRE(shape->Nearest(math::Ray{{0.5, 5, 0}, {0, -1, 0}}, 0, math::kInfinity, &hit));
    REQUIRE(hit.t == Approx(4));
    REQUIRE(hit.n == glm::dvec3(0, 1, 0));
    REQUIRE(hit.uv.y == Approx(1.5));  // POV-Ray's cap v: 2 - r / cap radius
    LocalHit hits[8];
    REQUIRE(shape->Hits(math::Ray{{0.5, 5, 0}, {0, -1, 0}}, 0, math::kInfinity, hits, 8) == 2);
    REQUIRE(shape->Inside({0.5, 0.5, 0.5}));
    REQUIRE_FALSE(shape->Inside({0.8, 0.5, 0.8}));
    REQUIRE_FALSE(shape->Inside({0, 1.5, 0}));
    const Bounds3 b = shape->ObjectBounds();
    REQUIRE(b.min == glm::dvec3(-1, 0, -1));
    REQUIRE(b.max == glm::dvec3(1, 1, 1));
    const auto open = SorShape::Create({s.points, true, false});
    REQUIRE_FALSE(open->Nearest(math::Ray{{0.5, 5, 0}, {0, -1, 0}}, 0, math::kInfinity, &hit));
}

TEST_CASE("Sor: sampled surface points are found with their normals", "[shapes][sor]") {
    const scene::Sor s{{{0.5, -1}, {1, 0}, {2, 1}, {1.5, 2}, {1, 3}, {0.5, 4}}, false, false};
    const auto shape = SorShape::Create(s);
    const std::vector<SorSegment> segments = SorSegments(s);
    math::Rng rng(11);
    LocalHit hits[16];
    int checked = 0;
    for (int i = 0; i < 600; ++i) {
        const SorSegment& g = segments[static_cast<std::size_t>(rng.Uniform() * segments.size())];
        const double y = g.y1 + (0.02 + 0.96 * rng.Uniform()) * (g.y2 - g.y1);
        const double r = std::sqrt(g.RadiusSquared(y)), theta = rng.Uniform() * 2 * M_PI;
        const glm::dvec3 q(r * std::cos(theta), y, r * std::sin(theta));
        const double slope = (3 * g.a * y + 2 * g.b) * y + g.c;
        const glm::dvec3 n = glm::normalize(glm::dvec3(q.x, -0.5 * slope, q.z));
        const glm::dvec3 dir = RandomUnit(rng);
        if (std::abs(glm::dot(dir, n)) < 0.1) continue;
        const int count = shape->Hits(math::Ray{q + 3.0 * dir, -dir}, 0, math::kInfinity, hits, 16);
        const LocalHit* found = nullptr;
        for (int k = 0; k < count; ++k)
            if (std::abs(hits[k].t - 3) < 1e-7) found = &hits[k];
        REQUIRE(found != nullptr);
        REQUIRE(glm::dot(glm::normalize(found->n), n) == Approx(1).margin(1e-9));
        // Just inside and just outside along the normal.
        REQUIRE(shape->Inside(q - 1e-6 * n));
        REQUIRE_FALSE(shape->Inside(q + 1e-6 * n));
        ++checked;
    }
    REQUIRE(checked > 400);
    // Straight down the axis: the top and bottom caps.
    REQUIRE(shape->Hits(math::Ray{{0, 10, 0}, {0, -1, 0}}, 0, math::kInfinity, hits, 16) == 2);
}
