#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include "renderer/math/rng.h"
#include "renderer/shapes/box.h"
#include "renderer/shapes/csg.h"
#include "renderer/shapes/modified_primitive.h"
#include "renderer/shapes/sphere.h"

using namespace nsc;
using namespace nsc::shapes;

namespace {

const Material kMaterial;

std::unique_ptr<Primitive> Sphere(glm::dvec3 c, double r, bool inverse = false) {
    return std::make_unique<TransformedPrimitive>(std::make_unique<SphereShape>(c, r),
                                                  math::Transform(), &kMaterial, 0, inverse);
}

std::unique_ptr<Primitive> Box(glm::dvec3 lo, glm::dvec3 hi) {
    return std::make_unique<TransformedPrimitive>(std::make_unique<BoxShape>(lo, hi),
                                                  math::Transform(), &kMaterial, 0, false);
}

// A unit sphere clipped by the box x <= 0 (half a sphere, open at x = 0).
std::unique_ptr<ModifiedPrimitive> HalfSphere() {
    ModifiedPrimitive::Modifiers m;
    m.clips.push_back(Box({-5, -5, -5}, {0, 5, 5}));
    return std::make_unique<ModifiedPrimitive>(Sphere({0, 0, 0}, 1), std::move(m));
}

std::vector<double> Crossings(const Primitive& p, const math::Ray& ray) {
    std::vector<SurfaceHit> hits;
    p.IntersectAll(ray, 0, math::kInfinity, hits);
    std::vector<double> ts;
    for (const auto& h : hits) ts.push_back(h.t);
    std::sort(ts.begin(), ts.end());
    return ts;
}

}  // namespace

TEST_CASE("clipped_by keeps the crossings inside the clip", "[modifiers]") {
    auto half = HalfSphere();
    // Along x from -5: the sphere's crossings are at x = -1 and 1; only x = -1 is kept.
    const math::Ray ray{{-5, 0, 0}, {1, 0, 0}};
    const std::vector<double> ts = Crossings(*half, ray);
    REQUIRE(ts.size() == 1);
    CHECK(ts[0] == Approx(4.0));
    SurfaceHit h;
    REQUIRE(half->Intersect(ray, 0, math::kInfinity, &h));
    CHECK(h.t == Approx(4.0));
    CHECK(h.ng.x == Approx(-1.0));
    // From +x the near crossing is clipped away: the ray meets the far (inner) side at x = -1.
    const math::Ray back{{5, 0, 0}, {-1, 0, 0}};
    REQUIRE(half->Intersect(back, 0, math::kInfinity, &h));
    CHECK(h.t == Approx(6.0));
    // A ray through the clipped-away half only.
    CHECK_FALSE(half->Intersect({{0.5, -5, 0}, {0, 1, 0}}, 0, math::kInfinity, &h));
    // Bounds (POV-Ray's choice of box): this clip's box is of more volume than the sphere's,
    // which stays; a clip box of less volume replaces it.
    CHECK(half->WorldBounds().max.x == Approx(1.0));
    ModifiedPrimitive::Modifiers m;
    m.clips.push_back(Box({-1, -1.5, -1}, {0, 1.5, 1}));
    ModifiedPrimitive small(Sphere({0, 0, 0}, 1), std::move(m));
    CHECK(small.WorldBounds().max.x == Approx(0.0));
    CHECK(small.WorldBounds().max.y == Approx(1.5));
}

TEST_CASE("a clipped object is inside only within its clips", "[modifiers]") {
    auto half = HalfSphere();
    CHECK(half->Inside({-0.5, 0, 0}));
    CHECK_FALSE(half->Inside({0.5, 0, 0}));   // in the sphere, outside the clip
    CHECK_FALSE(half->Inside({-0.5, 3, 0}));  // in the clip, outside the sphere
    // Random points: inside exactly where both are.
    math::Rng rng(7);
    auto sphere = Sphere({0, 0, 0}, 1);
    auto box = Box({-5, -5, -5}, {0, 5, 5});
    for (int i = 0; i < 2000; ++i) {
        auto u = [&] { return 3.0 * rng.Uniform() - 1.5; };
        const glm::dvec3 p(u(), u(), u());
        CHECK(half->Inside(p) == (sphere->Inside(p) && box->Inside(p)));
    }
}

TEST_CASE("CSG sees a clipped part's inside through its clip", "[modifiers]") {
    // intersection { half sphere, box }: a crossing is kept where the other part is inside;
    // the half sphere is inside only where x <= 0, and the clip's cut is no surface.
    std::vector<std::unique_ptr<Primitive>> kids;
    kids.push_back(HalfSphere());
    kids.push_back(Box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}));
    CsgPrimitive inter(scene::Csg::Op::Intersection, std::move(kids), false);
    // Along x: the sphere's x = -1 (outside the box), its x = 1 (clipped away), the box's
    // x = -0.5 (inside the half sphere: kept) and x = 0.5 (outside the clip: dropped).
    const std::vector<double> ts = Crossings(inter, {{-5, 0, 0}, {1, 0, 0}});
    REQUIRE(ts.size() == 1);
    CHECK(ts[0] == Approx(4.5));
}

TEST_CASE("bounded_by: rays that miss every bound miss the object", "[modifiers]") {
    // A sphere of radius 2 bounded by a smaller sphere: seen only along rays meeting the bound,
    // where it is met anywhere along them (also outside the bound).
    ModifiedPrimitive::Modifiers m;
    m.bounds.push_back(Sphere({0, 0, 0}, 1));
    ModifiedPrimitive bounded(Sphere({0, 0, 0}, 2), std::move(m));
    SurfaceHit h;
    REQUIRE(bounded.Intersect({{0.5, 0, -5}, {0, 0, 1}}, 0, math::kInfinity, &h));
    CHECK(h.p.z == Approx(-std::sqrt(4.0 - 0.25)));  // outside the bound
    CHECK_FALSE(bounded.Intersect({{1.5, 0, -5}, {0, 0, 1}}, 0, math::kInfinity, &h));
    // A ray starting inside the bound reaches the object, whatever its direction.
    CHECK(bounded.Intersect({{0, 0, 0}, {0, 1, 0}}, 0, math::kInfinity, &h));
    CHECK(h.t == Approx(2.0));
    // The BVH holds it by the bound's box, the smaller.
    CHECK(bounded.WorldBounds().max.x == Approx(1.0));
    // Inside is the object's own: bounds do not cut the solid.
    CHECK(bounded.Inside({1.5, 0, 0}));
}

TEST_CASE("no_image and no_reflection hide the object from those rays", "[modifiers]") {
    ModifiedPrimitive::Modifiers m;
    m.noImage = true;
    ModifiedPrimitive hidden(Sphere({0, 0, 0}, 1), std::move(m));
    const math::Ray ray{{0, 0, -5}, {0, 0, 1}};
    SurfaceHit h;
    RayQuery q;
    q.kind = RayKind::Image;
    CHECK_FALSE(hidden.IntersectQuery(ray, 0, math::kInfinity, q, &h));
    q.kind = RayKind::Reflected;
    CHECK(hidden.IntersectQuery(ray, 0, math::kInfinity, q, &h));
    q.kind = RayKind::Other;  // shadow rays: it still casts shadows
    CHECK(hidden.IntersectQuery(ray, 0, math::kInfinity, q, &h));
    ModifiedPrimitive::Modifiers r;
    r.noReflection = true;
    ModifiedPrimitive unmirrored(Sphere({0, 0, 0}, 1), std::move(r));
    q.kind = RayKind::Reflected;
    CHECK_FALSE(unmirrored.IntersectQuery(ray, 0, math::kInfinity, q, &h));
    q.kind = RayKind::Image;
    CHECK(unmirrored.IntersectQuery(ray, 0, math::kInfinity, q, &h));
}

TEST_CASE("BoxVolume is POV-Ray's measure of boxes", "[modifiers]") {
    CHECK(BoxVolume(math::Bounds3({0, 0, 0}, {1, 2, 3})) == Approx(6.0));
    CHECK(BoxVolume(math::Bounds3()) == 0.0);
    CHECK(std::isinf(BoxVolume(math::Bounds3({0, 0, 0}, {math::kInfinity, 1, 1}))));
}
