#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/accuracy/random_patches.h"
#include "renderer/accuracy/reference_compare.h"
#include "renderer/accuracy/shadow_compare.h"
#include "renderer/accuracy/subdivision_reference.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/nurbs/surface.h"

using namespace nsc;
using namespace nsc::accuracy;

namespace {

scene::Description OneObject(const scene::NurbsPatch& p, const glm::dmat4& m = glm::dmat4(1.0)) {
    scene::Description d;
    scene::Object o;
    o.shape = p;
    o.worldFromObject = m;
    d.objects.push_back(o);
    return d;
}

/// The quarter of the unit circle in x-z from (1, 0) to (0, 1) (rational quadratic, middle
/// weight sqrt(1/2)), extruded along y from -1 to 1: an exact cylinder piece.
scene::NurbsPatch QuarterCylinder() {
    scene::NurbsPatch p;
    p.orderU = 3, p.orderV = 2, p.countU = 3, p.countV = 2;
    p.knotsU = {0, 0, 0, 1, 1, 1};
    p.knotsV = {0, 0, 1, 1};
    const double w = std::sqrt(0.5);
    for (double y : {-1.0, 1.0}) {
        p.points.push_back({1, y, 0, 1});
        p.points.push_back({1, y, 1, w});
        p.points.push_back({0, y, 1, 1});
    }
    return p;
}

/// A quadratic B-spline serpentine in x-z (the folds_multiple_roots case), extruded along y.
scene::NurbsPatch Serpentine() {
    const double C[8][2] = {{-1.0, -1.2}, {1.5, -1.2}, {1.5, -0.4}, {-1.5, -0.4},
                            {-1.5, 0.4},  {1.5, 0.4},  {1.5, 1.2},  {-1.0, 1.2}};
    scene::NurbsPatch p;
    p.orderU = 3, p.orderV = 2, p.countU = 8, p.countV = 2;
    p.knotsU = {0, 0, 0, 1, 2, 3, 4, 5, 6, 6, 6};
    p.knotsV = {0, 0, 1, 1};
    for (double y : {-1.0, 1.0})
        for (const auto& c : C) p.points.push_back({c[0], y, c[1], 1});
    p.uRange = {0, 6};
    return p;
}

}  // namespace

TEST_CASE("DeBoorPoint agrees with the kernel's evaluation and Bézier decomposition",
          "[accuracy][reference]") {
    // The reference shares only the kernel's decomposition; check it, and the kernel's own
    // evaluation, against the independent Cox–de Boor sum on the random cases' surfaces.
    for (std::uint64_t seed = 1; seed <= 4; ++seed)
        for (const scene::Object& o : RandomRationalCase(seed).objects) {
            const auto& p = std::get<scene::NurbsPatch>(o.shape);
            const nurbs::Surface s(p);
            const double scale = glm::length(s.HullBounds().Diagonal());
            for (const nurbs::BezierPatch& b : s.DecomposeBezier())
                for (int k = 0; k < 5; ++k) {
                    const double u = b.u0 + (b.u1 - b.u0) * (0.1 + 0.2 * k);
                    const double v = b.v0 + (b.v1 - b.v0) * (0.9 - 0.2 * k);
                    const glm::dvec3 ref = DeBoorPoint(p, u, v);
                    CHECK(glm::length(b.Evaluate(u, v) - ref) <= 1e-12 * scale);
                    CHECK(glm::length(s.Evaluate(u, v) - ref) <= 1e-12 * scale);
                }
        }
}

TEST_CASE("the subdivision reference finds an exact rational root", "[accuracy][reference]") {
    const SubdivisionReference ref(OneObject(QuarterCylinder()));
    REQUIRE(ref.SurfaceCount() == 1);
    // Along +x at z = 0.6, y = 0.25: the circle x^2 + z^2 = 1 at x = 0.8, from x = -2.
    const ReferenceRay r = ref.Trace({-2, 0.25, 0.6}, {1, 0, 0}, 1e-9);
    REQUIRE_FALSE(r.unresolved);
    REQUIRE(r.roots.size() == 1);
    CHECK(r.roots[0].t == Approx(2.8).epsilon(1e-13));
    CHECK(glm::length(r.roots[0].point - glm::dvec3(0.8, 0.25, 0.6)) < 1e-12);
    CHECK(r.roots[0].uv.y == Approx(0.625).epsilon(1e-12));
    CHECK_FALSE(r.roots[0].bySubdivisionOnly);
    // Through a transform: the same surface scaled by 2 and moved.
    const glm::dmat4 m = glm::dmat4(2.0, 0, 0, 0, 0, 2.0, 0, 0, 0, 0, 2.0, 0, 1, 2, 3, 1);
    const SubdivisionReference moved(OneObject(QuarterCylinder(), m));
    const ReferenceRay r2 = moved.Trace({-2, 2.5, 4.2}, {1, 0, 0}, 1e-9);
    REQUIRE(r2.roots.size() == 1);
    CHECK(r2.roots[0].t == Approx(4.6).epsilon(1e-13));
    // A ray past the arc, and one with its root behind tMin, have none.
    CHECK(ref.Trace({-2, 0.25, 1.2}, {1, 0, 0}, 1e-9).roots.empty());
    CHECK(ref.Trace({-2, 0.25, 0.6}, {1, 0, 0}, 3.0).roots.empty());
}

TEST_CASE("the subdivision reference finds every root of a folded surface",
          "[accuracy][reference]") {
    const scene::NurbsPatch p = Serpentine();
    const SubdivisionReference ref(OneObject(p));
    // Brute force in 1-D: the curve's crossings of the line x = x0 (the surface is extruded
    // along y, so a ray along z at x0 crosses it there), by sign changes on a fine grid.
    for (double x0 : {-0.7, 0.0, 0.3, 1.1}) {
        int expected = 0;
        double prev = DeBoorPoint(p, 0, 0).x - x0;
        for (int k = 1; k <= 60000; ++k) {
            const double f = DeBoorPoint(p, 6.0 * k / 60000, 0).x - x0;
            if ((f > 0) != (prev > 0)) ++expected;
            prev = f;
        }
        const ReferenceRay r = ref.Trace({x0, 0.1, -5}, {0, 0, 1}, 1e-9);
        REQUIRE_FALSE(r.unresolved);
        CHECK(int(r.roots.size()) == expected);
        CHECK(expected >= 3);
        for (size_t i = 0; i < r.roots.size(); ++i) {
            const glm::dvec3 on = DeBoorPoint(p, r.roots[i].uv.x, r.roots[i].uv.y);
            CHECK(glm::length(on - r.roots[i].point) < 1e-11);
            CHECK(std::abs(r.roots[i].point.x - x0) < 1e-11);
            if (i > 0) CHECK(r.roots[i].t > r.roots[i - 1].t);
        }
    }
}

TEST_CASE("the reference's roots on the random cases lie on the surface and the ray",
          "[accuracy][reference]") {
    const scene::Description d = RandomRationalCase(1);
    const SubdivisionReference ref(d);
    const double diag = ref.Diagonal();
    const std::vector<ReferenceRay> rays = TraceCameraRays(ref, d.camera, 24, 24, 2);
    long multi = 0, hits = 0;
    for (const ReferenceRay& r : rays) {
        REQUIRE_FALSE(r.unresolved);
        hits += r.roots.empty() ? 0 : 1;
        multi += r.roots.size() >= 3 ? 1 : 0;
        for (const ReferenceRoot& root : r.roots) {
            const auto on = ref.PointAt(root.objectIndex, root.uv, root.point);
            REQUIRE(on);
            CHECK(glm::length(*on - root.point) < 1e-9 * diag);
        }
    }
    CHECK(hits > 24 * 24 / 4);
    CHECK(multi > 0);  // the sheets: rays crossing three times or more
}

TEST_CASE("CompareToReference tells farther roots from hits off the surface",
          "[accuracy][reference]") {
    const SubdivisionReference ref(OneObject(Serpentine()));
    std::vector<ReferenceRay> rays = {
        ref.Trace({0, 0.1, -5}, {0, 0, 1}, 1e-9), ref.Trace({0, 0.1, -5}, {0, 0, 1}, 1e-9),
        ref.Trace({0, 0.1, -5}, {0, 0, 1}, 1e-9), ref.Trace({0, 0.1, -5}, {0, 0, 1}, 1e-9),
        ref.Trace({5, 0.1, -5}, {0, 0, 1}, 1e-9)};
    REQUIRE(rays[0].roots.size() >= 3);
    auto hitAt = [&](const ReferenceRoot& r, double shift) {
        render::PixelHit h;
        h.t = r.t + shift;
        h.point = r.point + glm::dvec3(0, 0, shift);
        h.objectIndex = r.objectIndex;
        h.uv = r.uv;
        h.method = render::IdOf(scene::NurbsMethod::Clip);
        return h;
    };
    std::vector<render::PixelHit> hits = {hitAt(rays[0].roots[0], 0), hitAt(rays[1].roots[1], 0),
                                          hitAt(rays[2].roots[0], 0.05), render::PixelHit{},
                                          hitAt(rays[0].roots[0], 0)};
    const ReferenceComparison c = CompareToReference(ref, rays, hits);
    CHECK(c.agree == 1);
    CHECK(c.farther == 1);
    CHECK(c.off == 1);
    CHECK(c.holes == 1);
    CHECK(c.falseHits == 1);
    CHECK(c.fartherMax > 0);
    CHECK(c.uvErrorMax < 1e-12);
}

TEST_CASE("shadow rays: the reference's answers, and clip agreeing with them",
          "[accuracy][reference]") {
    // A bilinear plate at z = 2 and a small one at z = 1.5 off to the side, between the plate's
    // right half and a light at (4, 0, 0.5): part of the plate is in shadow.
    auto plate = [](double x0, double x1, double y0, double y1, double z) {
        scene::NurbsPatch p;
        p.orderU = p.orderV = 2, p.countU = p.countV = 2;
        p.knotsU = p.knotsV = {0, 0, 1, 1};
        p.points = {{x0, y0, z, 1}, {x1, y0, z, 1}, {x0, y1, z, 1}, {x1, y1, z, 1}};
        return p;
    };
    scene::Description d;
    for (const scene::NurbsPatch& p : {plate(-1, 1, -1, 1, 2), plate(1.5, 2.5, -0.5, 0.5, 1.5)}) {
        scene::Object o;
        o.shape = p;
        d.objects.push_back(o);
    }
    d.camera.location = {0, 0, -3};
    d.camera.direction = {0, 0, 2};
    d.camera.right = {1, 0, 0};
    scene::Light light;
    light.position = {4, 0, 0.5};
    d.lights.push_back(light);
    const SubdivisionReference ref(d);
    const std::vector<ReferenceRay> rays = TraceCameraRays(ref, d.camera, 16, 16, 1);
    const std::vector<signed char> shadows = ReferenceShadows(d, ref, rays, 2);
    REQUIRE(shadows.size() == rays.size());
    long lit = 0, dark = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
        if (shadows[i] < 0) continue;
        // Independently: the segment from the hit to the light crosses z = 1.5 inside plate 2.
        const glm::dvec3 p = rays[i].roots.front().point;
        const double f = (p.z - 1.5) / (p.z - 0.5);
        const glm::dvec3 q = p + f * (light.position - p);
        const bool expected = rays[i].roots.front().objectIndex == 0 && q.x > 1.5 && q.x < 2.5 &&
                              q.y > -0.5 && q.y < 0.5;
        CHECK(bool(shadows[i]) == expected);
        (shadows[i] ? dark : lit) += 1;
    }
    CHECK(dark > 5);
    CHECK(lit > 5);
    const ShadowComparison c = CompareShadowRays(d, ref, rays, shadows, scene::NurbsMethod::Clip);
    CHECK(c.rays == dark + lit);
    CHECK(c.occluded == dark);
    CHECK(c.leaks == 0);
    CHECK(c.falseShadows == 0);
}
